// The app's DOM-free parts wired as App.ts wires them, against a recording Display and a fake
// worker port: what the page would show and what it would send the worker, without a browser.
import type { EdgeTrack } from '../web/src/analysis/edgeTracks';
import type { SceneBundle } from '../web/src/model/bundle';
import type { MotionEvent } from '../web/src/model/motion';
import { AppState, type Display, type SimPort } from '../web/src/app/AppState';
import { EditCommands } from '../web/src/app/EditCommands';
import { RetimeCommands } from '../web/src/app/RetimeCommands';
import { Transport } from '../web/src/app/Transport';
import { WorkerRouter } from '../web/src/app/WorkerRouter';
import type { FromWorker, ToWorker } from '../web/src/worker/protocol';

export const DT = 0.002;
export const ev = (t: number, action: string, x = 0.5, y = 0.5): MotionEvent => ({ t, action, x, y });
/** A take of 101B's actions (the platform palette's). */
export const TAKE: MotionEvent[] = [ev(0, 'stand-forward'), ev(0.5, 'crouch-forward'), ev(1.5, 'takeoff-forward'), ev(1.8, 'pike')];

/** Every Display call, and the texts the page would show. */
export class RecordingDisplay implements Display {
  calls: string[] = [];
  said: string[] = [];
  errors: { message: string; fatal: boolean }[] = [];
  errorVisible = false;
  motionChoice = '';
  marked = -1;
  takeName = '';
  takeEnd = 0;
  tracks: EdgeTrack[] = [];
  duration = 0;
  speed = 1;
  get lastSaid(): string | undefined {
    return this.said.at(-1);
  }
  private log(name: string): void {
    this.calls.push(name);
  }
  say(text: string): void { this.log('say'); this.said.push(text); }
  showError(message: string, fatal: boolean): void { this.log('showError'); this.errors.push({ message, fatal }); this.errorVisible = true; }
  hideError(): void { this.log('hideError'); this.errorVisible = false; }
  showEvents(): void { this.log('showEvents'); }
  showSelection(): void { this.log('showSelection'); }
  showTakeState(): void { this.log('showTakeState'); }
  showMetrics(): void { this.log('showMetrics'); }
  showRetimeStatus(): void { this.log('showRetimeStatus'); }
  updateButtons(): void { this.log('updateButtons'); }
  showSpeed(s: number): void { this.log('showSpeed'); this.speed = s; }
  showTakeName(name: string): void { this.log('showTakeName'); this.takeName = name; }
  markPreset(index: number): void { this.log('markPreset'); this.marked = index; }
  showMotionChoice(choice: string): void { this.log('showMotionChoice'); this.motionChoice = choice; }
  setDuration(seconds: number): void { this.log('setDuration'); this.duration = seconds; }
  setTakeEnd(seconds: number): void { this.log('setTakeEnd'); this.takeEnd = seconds; }
  showMarks(tracks: EdgeTrack[]): void { this.log('showMarks'); this.tracks = tracks; }
  showHud(): void { this.log('showHud'); }
  showControls(): void { this.log('showControls'); }
  showLoop(): void { this.log('showLoop'); }
  showStabilizer(): void { this.log('showStabilizer'); }
  clearCurve(): void { this.log('clearCurve'); }
}

/** The requests the page sent the worker, as the worker would receive them. */
export class FakeSim implements SimPort {
  sent: ToWorker[] = [];
  seek(step: number): void { this.sent.push({ op: 'seek', step }); }
  setEvents(events: MotionEvent[], rev: number, ghost = false): void { this.sent.push({ op: 'setEvents', events, rev, ghost }); }
  press(action: string, x: number, y: number, live: boolean, rev: number, step?: number): void { this.sent.push({ op: 'setAction', action, x, y, live, rev, step }); }
  retime(events: MotionEvent[]): void { this.sent.push({ op: 'retime', events }); }
  last<O extends ToWorker['op']>(op: O): Extract<ToWorker, { op: O }> | undefined {
    return this.sent.filter((m) => m.op === op).at(-1) as Extract<ToWorker, { op: O }> | undefined;
  }
  count(op: ToWorker['op']): number {
    return this.sent.filter((m) => m.op === op).length;
  }
}

export interface Harness {
  state: AppState;
  display: RecordingDisplay;
  sim: FakeSim;
  transport: Transport;
  editing: EditCommands;
  retiming: RetimeCommands;
  router: WorkerRouter;
  /** The playhead (the time of the frame on screen), set by the test. */
  playhead: { t: number };
  saves: { n: number };
  optimizeCancels: { n: number };
  frames: { time: number; jump: boolean }[];
  /** The worker's messages, through the router. */
  worker(msg: FromWorker): void;
  /** The worker loaded `events` (a 'ready' for the current revision). */
  ready(events?: MotionEvent[], durationSteps?: number): void;
  /** The worker resimulated the latest setEvents to its end. */
  resimulated(stateHash?: string): void;
}

export function harness(bundle?: SceneBundle): Harness {
  const state = new AppState();
  state.bundle = bundle;
  const display = new RecordingDisplay();
  const sim = new FakeSim();
  const playhead = { t: 0 };
  const saves = { n: 0 };
  const optimizeCancels = { n: 0 };
  const frames: { time: number; jump: boolean }[] = [];
  const autosave = { schedule: () => void saves.n++ };
  // eslint-disable-next-line prefer-const
  let retiming: RetimeCommands;
  const transport = new Transport(state, display, sim, { cancelRetime: () => retiming.cancel() });
  const editing = new EditCommands(state, display, sim, transport, autosave,
    { playhead: () => playhead.t, cancelRetime: () => retiming.cancel(), cancelModes: () => retiming.cancelModes() });
  retiming = new RetimeCommands(state, display, sim, transport, editing, { playhead: () => playhead.t, cancelOptimize: () => void optimizeCancels.n++ });
  const router = new WorkerRouter(state, display, { receive: (_p, _g, time, jump) => void frames.push({ time, jump }) }, transport, editing, retiming, autosave, () => 0);
  const h: Harness = {
    state, display, sim, transport, editing, retiming, router, playhead, saves, optimizeCancels, frames,
    worker: (msg) => router.route(msg),
    ready: (events = TAKE, durationSteps = 2500) => router.route({ op: 'ready', protocol: 1, sceneId: 'platform-5m', bodyCount: 13, dt: DT, durationSteps, events }),
    resimulated: (stateHash = 'feedfacefeedface') => {
      const m = sim.last('setEvents')!;
      router.route({ op: 'take', rev: m.rev, events: m.events, steps: 2500, stateHash, blownUp: false, metrics: { cost: 0.5, submerged: 2.1 }, verdict: null, resumedFrom: 0, wallMs: 1, ghostSteps: m.ghost ? 2500 : 0, tracks: [], splash: null, overlay: null as never, complete: true });
    },
  };
  return h;
}

/** A frame message at `step`. */
export function frame(step: number, cause: 'step' | 'seek' | 'take' | 'load' | 'retime' = 'step', finished = false, takeSteps = 2500): FromWorker {
  return { op: 'frame', cause, poses: new Float32Array(4), time: step * DT, stepCount: step, finished, replay: true, takeSteps };
}
