// The simulation worker's messages, routed into the app's state and the page: a take loaded
// ('ready'), a resimulated take ('take'), a frame, a live press that came back ('events'), a run's
// end ('finished') and errors. Answers for an older revision (a newer edit is on its way) are
// ignored; a refused edit is withdrawn so the page shows what the worker holds. DOM-free
// (tests/workerRouter.test.ts).
import type { MotionEvent } from '../model/motion';
import type { FromWorker, TakeMsg } from '../worker/protocol';
import { type AppState, type Display, type SaveScheduler, showEvents } from './AppState';
import type { EditCommands } from './EditCommands';
import type { RetimeCommands } from './RetimeCommands';
import type { Transport } from './Transport';

/** Where frames go (FrameInterpolator). */
export interface FrameSink {
  receive(poses: Float32Array, ghost: Float32Array | null, time: number, jump: boolean, nowMs: number): void;
}

export const READY_NOTE = 'Ready. Press Play (Space) to run; press palette buttons to act at the playhead.';

export class WorkerRouter {
  constructor(
    private readonly state: AppState,
    private readonly display: Display,
    private readonly frames: FrameSink,
    private readonly transport: Transport,
    private readonly editing: EditCommands,
    private readonly retiming: RetimeCommands,
    private readonly autosave: SaveScheduler,
    private readonly now: () => number = () => performance.now(),
  ) {}

  route(msg: FromWorker): void {
    const s = this.state;
    const d = this.display;
    switch (msg.op) {
      case 'ready':
        s.ready = s.workerHasSim = true;
        s.fatal = false;
        s.clock.dt = msg.dt;
        s.durationSteps = msg.durationSteps;
        d.setDuration(msg.durationSteps * msg.dt, msg.dt);
        d.clearCurve();
        s.ghostSteps = 0;
        s.finished = false;
        s.finalHash = null;
        s.edits.load(msg.events);
        showEvents(s, d, -1, false);
        if (s.pendingTake) {
          s.takeName = s.pendingTake.name;
          s.motionDuration = s.pendingTake.duration;
          s.presetIndex = s.pendingTake.preset;
          d.showTakeName(s.takeName);
          s.pendingTake = null;
        }
        d.markPreset(s.presetIndex);
        s.motionChoice = s.presetIndex >= 0 ? String(s.presetIndex) : '';
        d.showMotionChoice(s.motionChoice);
        d.hideError();
        s.playing = s.autoplay;
        s.autoplay = false;
        d.say(s.restoredNote ?? (s.playing ? 'Playing.' : READY_NOTE));
        s.restoredNote = null;
        this.autosave.schedule();
        d.updateButtons();
        break;
      case 'take':
        this.onTake(msg);
        break;
      case 'frame': {
        this.frames.receive(msg.poses, msg.ghost ?? null, msg.time, msg.cause !== 'step', this.now());
        s.takeSteps = msg.takeSteps;
        s.playheadStep = msg.stepCount;
        d.setTakeEnd(msg.takeSteps * s.dt);
        if (msg.metrics) {
          s.metrics = msg.metrics;
          d.showMetrics();
        }
        if (msg.hud) d.showHud(msg.hud);
        if (msg.ghostSteps !== undefined && msg.ghostSteps !== s.ghostSteps) {
          s.ghostSteps = msg.ghostSteps;
          d.updateButtons();
        }
        d.showStabilizer(msg.stabilizer ?? null);
        s.liveEdgeDeg = msg.edgeDeg ?? NaN;
        if (msg.cause === 'seek') this.transport.seekArrived(msg.stepCount);
        const was = s.finished;
        s.finished = msg.finished;
        if (!msg.finished) s.finalHash = null;
        if (msg.finished && s.playing) {
          s.playing = false;
          this.retiming.end();
        }
        if (was !== s.finished || msg.cause !== 'step') d.updateButtons();
        break;
      }
      case 'events': {
        // A live press came back: the take is cut there and goes on live.
        if (msg.rev !== s.edits.revision) break;
        this.editing.clearResult();
        if (s.modes.retime) {
          this.retiming.pressed(msg.events);
          break;
        }
        s.edits.accept(msg.rev, msg.events);
        showEvents(s, d, msg.index, false);
        const a = s.bundle?.palette.action(msg.added.action);
        d.say(`Recorded “${a?.label ?? msg.added.action}” at ${msg.added.t.toFixed(3)} s (x ${msg.added.x.toFixed(2)}, y ${msg.added.y.toFixed(2)}) — going on live from there.`);
        this.autosave.schedule();
        break;
      }
      case 'finished':
        s.finished = true;
        s.playing = false;
        s.finalHash = msg.stateHash;
        if (msg.controls) {
          s.controls = msg.controls;
          d.showControls();
        }
        s.metrics = msg.metrics;
        d.showMetrics();
        if (!s.takeHash) {
          // A live run reached its end: now the take is complete.
          s.takeHash = msg.stateHash;
          s.takeCost = msg.metrics.submerged !== undefined ? msg.metrics.cost : null;
          s.verdict = msg.verdict;
        }
        s.runSeen = true;
        d.showTakeState();
        this.retiming.end();
        d.say(msg.blownUp
          ? 'The run stopped early: the simulation became unstable.'
          : `Run finished at ${msg.time.toFixed(3)} s. Play replays the take; edit it and it resimulates at once.`);
        d.updateButtons();
        break;
      case 'stateBefore':
      case 'hash':
      case 'snapshot':
        break; // answers to requests (SimClient resolves them)
      case 'error':
        if (msg.kind === 'blownUp') s.playing = false;
        if (msg.op2 === 'setAction') s.modes.retime?.refused();
        // A refused edit is withdrawn: the page shows the events the worker kept.
        if ((msg.op2 === 'setAction' || msg.op2 === 'setEvents') && s.edits.refuse(s.edits.revision) && !s.modes.retime) showEvents(s, d, -1, false);
        s.failed(msg.message, msg.fatal);
        d.showError(msg.message, msg.fatal);
        if (msg.fatal) s.workerHasSim = false;
        if (msg.kind === 'model' && !s.ready) {
          // The worker kept its previous simulation, if it had one: carry on with it.
          s.ready = s.workerHasSim;
          s.pendingTake = null;
          s.autoplay = false;
          s.restoredNote = null;
          d.showMotionChoice(s.motionChoice);
          d.say(s.ready ? 'That motion could not be loaded; the previous take is still here.' : 'The scene could not be loaded.');
        }
        d.updateButtons();
        break;
      case 'controls':
        s.controls = msg.controls;
        d.showControls();
        break;
      default: {
        const never: never = msg;
        void never;
      }
    }
  }

  private onTake(msg: TakeMsg): void {
    const s = this.state;
    const before = s.events;
    if (!s.edits.accept(msg.rev, msg.events)) return; // a newer edit is on its way
    // A driven take is simulated as it is played: its hash and verdict come when it finishes.
    s.takeHash = msg.complete ? msg.stateHash : null;
    s.takeCost = msg.metrics.submerged !== undefined ? msg.metrics.cost : null;
    s.verdict = msg.complete ? msg.verdict : null;
    // A new take's verdict waits for its run's end (the worker says 'finished' again if the
    // playhead is already there).
    s.runSeen = false;
    s.controls = msg.controls ?? null;
    this.display.showControls();
    s.ghostSteps = msg.ghostSteps;
    s.takeSteps = msg.steps;
    this.display.setTakeEnd(msg.steps * s.dt);
    this.display.showMarks(msg.tracks, msg.splash, msg.overlay, msg.complete);
    // A paused press comes back here with the inserted event: select it.
    const sel = s.selected >= 0 && s.selected < msg.events.length ? s.selected : -1;
    const idx = firstDiff(before, msg.events);
    if (idx < Math.max(before.length, msg.events.length)) {
      showEvents(s, this.display, idx < msg.events.length && msg.events.length > before.length ? idx : sel, s.armed && msg.events.length === before.length);
      this.autosave.schedule();
    }
    this.display.showTakeState();
    if (msg.blownUp) this.display.say(`The edited take blows up at ${(msg.steps * s.dt).toFixed(3)} s: ${msg.error ?? 'unstable simulation'}. Undo (Ctrl+Z) to go back.`);
    this.display.updateButtons();
  }
}

/** The index of the first event that differs between two lists (the shorter's length when one extends the other). */
export function firstDiff(a: readonly MotionEvent[], b: readonly MotionEvent[]): number {
  const n = Math.min(a.length, b.length);
  for (let i = 0; i < n; i++) if (a[i].t !== b[i].t || a[i].action !== b[i].action || a[i].x !== b[i].x || a[i].y !== b[i].y) return i;
  return n;
}
