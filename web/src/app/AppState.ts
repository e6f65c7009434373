// What the app knows, in one DOM-free object the command modules share (Transport, EditCommands,
// RetimeCommands, WorkerRouter, the test hook), and `Display`, what they ask the page to show.
// The modules change the state and then call Display, which only renders the state: so each module
// is tested in Node against a recording Display (tests/appCommands.test.ts, tests/workerRouter.test.ts).
import type { EdgeTrack } from '../analysis/edgeTracks';
import type { Splash } from '../analysis/waterSplash';
import type { OverlayTrack } from '../analysis/overlays';
import type { SceneBundle } from '../model/bundle';
import type { Motion, MotionEvent } from '../model/motion';
import type { EntryMetrics } from '../sim/SimCore';
import type { HudItem, Verdict } from '../sports/sport';
import { Modes } from './Modes';
import { PlaybackClock } from './PlaybackClock';
import { copyEvents, TakeEdits } from './TakeEdits';
import type { Goal } from '../model/goal';

export const MAX_HISTORY = 200;

export class AppState {
  // The transport: whether the simulation can be used, and the playhead's state.
  ready = false;
  fatal = false;
  /** The worker holds a simulation (a failed load keeps the previous one). */
  workerHasSim = false;
  playing = false;
  /** Play as soon as the loading take is ready (a gallery pick). */
  autoplay = false;
  /** The playhead is at the end of a finished take. */
  finished = false;
  /** The playhead's step, as the worker's last frame gave it. */
  playheadStep = 0;
  /** Playing backward (J): the page seeks back each frame instead of stepping on. */
  reverse = false;
  /** A loop range in steps ([ and ]): playback wraps from its end to its start. */
  loop: { from: number; to: number } | null = null;
  durationSteps = 0;
  takeSteps = 0;

  // The take: its events (the one list, in `edits`), the selection, what is known of its result.
  readonly edits = new TakeEdits(MAX_HISTORY);
  readonly modes = new Modes();
  readonly clock = new PlaybackClock();
  bundle?: SceneBundle;
  selected = -1;
  /** The selection was made on the timeline: a press in its button changes its parameters. */
  armed = false;
  finalHash: string | null = null;
  takeHash: string | null = null;
  takeCost: number | null = null;
  verdict: Verdict | null = null;
  /** The playhead reached the end of this take (the worker said it finished): only then is the
   *  verdict shown, so a gallery pick or an edit does not give the result away before the run. */
  runSeen = false;
  metrics: EntryMetrics | null = null;
  ghostSteps = 0;
  /** The edge angle at the live edge, as the worker's last frame gave it (NaN: none there). */
  liveEdgeDeg = NaN;
  takeName = 'untitled take';
  motionDuration: number | undefined;
  /** The take's recorded controls (a driven take: a gamepad ride), as the worker last sent them. */
  controls: Record<string, number[]> | null = null;
  presetIndex = -1;
  /** The take being loaded: it becomes the take's name and preset when the worker is ready. */
  pendingTake: { name: string; duration?: number; preset: number } | null = null;
  /** The motion list's value for the take on screen (put back when a load fails). */
  motionChoice = '';
  /** The status line once the loading take is ready (restored, opened from a file or link). */
  restoredNote: string | null = null;
  /** A challenge link's goal: the page says whether its own judging of the take meets it. */
  goal: Goal | null = null;
  lastError: string | null = null;

  /** The events on screen: the take's, or during a retiming run the run's. */
  get events(): readonly MotionEvent[] {
    return this.modes.retime?.events ?? this.edits.list;
  }

  get dt(): number {
    return this.clock.dt;
  }

  /** The simulation is ready and has not failed: commands may run. */
  get usable(): boolean {
    return this.ready && !this.fatal;
  }

  /** Selects event `i` of those on screen (-1, or out of range: none); armed only with a selection. */
  setSelection(i: number, armed: boolean): void {
    this.selected = i >= 0 && i < this.events.length ? i : -1;
    this.armed = this.selected >= 0 && armed;
  }

  /** The take changed: its hash, cost and verdict are not known until it is simulated again. */
  forgetResult(): void {
    this.takeHash = null;
    this.takeCost = null;
    this.verdict = null;
  }

  /** An error was reported; a fatal one stops the transport until the simulation restarts. */
  failed(message: string, fatal: boolean): void {
    this.lastError = message;
    if (fatal) {
      this.fatal = true;
      this.playing = false;
    }
  }

  /** An event's action as the page names it: “label”. */
  label(e: MotionEvent | undefined): string {
    return e ? `“${this.bundle?.palette.action(e.action)?.label ?? e.action}”` : 'event';
  }

  /** The take as a motion (saved, shared, autosaved). */
  currentMotion(): Motion {
    const motion: Motion = { scene: this.bundle?.scene.id ?? '', name: this.takeName, events: copyEvents(this.edits.list), duration: this.motionDuration };
    if (this.controls && Object.keys(this.controls).length > 0) {
      motion.controls = this.controls;
      // A new ride lasts as long as it was ridden (its recorded controls end there).
      if (motion.duration === undefined && this.takeSteps > 0) motion.duration = Number((this.takeSteps * this.dt).toFixed(6));
    }
    return motion;
  }
}

/** What the command modules ask the page to show; every method renders the state as it is now. */
export interface Display {
  say(text: string): void;
  /** The error banner (a fatal one offers a restart) and the buttons. */
  showError(message: string, fatal: boolean): void;
  hideError(): void;
  /** The events on screen and the selection (timeline, palette, detail, Save and Share). */
  showEvents(): void;
  /** Only the selection changed. */
  showSelection(): void;
  /** The final hash and the judge's verdict. */
  showTakeState(): void;
  showMetrics(): void;
  showRetimeStatus(): void;
  updateButtons(): void;
  showSpeed(s: number): void;
  showTakeName(name: string): void;
  /** The gallery's mark on preset `index` (-1: none). */
  markPreset(index: number): void;
  /** The motion list's value. */
  showMotionChoice(choice: string): void;
  /** The timeline's length and time step. */
  setDuration(seconds: number, dt: number): void;
  /** How far the take is simulated. */
  setTakeEnd(seconds: number): void;
  /** The loop range on the timeline (state.loop). */
  showLoop(): void;
  /** The take's recorded controls on the timeline (state.controls; none clears them). */
  showControls(): void;
  /** The marks the take left: its tracks in the snow, its splash on the water; and its physics overlays. */
  showMarks(tracks: EdgeTrack[], splash: Splash | null, overlay: OverlayTrack | null, complete: boolean): void;
  /** The sport's live readout (the gamepad mode's HUD); empty hides it. */
  showHud(items: readonly HudItem[]): void;
  /** The stabilizer's force as an arrow (null hides it). */
  showStabilizer(force: readonly number[] | null): void;
  /** Removes an optimization's cost curve from the timeline. */
  clearCurve(): void;
}

/** The worker requests the commands send (SimClient). */
export interface SimPort {
  seek(step: number): void;
  setEvents(events: MotionEvent[], rev: number, ghost?: boolean): void;
  press(action: string, x: number, y: number, live: boolean, rev: number, step?: number): void;
  retime(events: MotionEvent[]): void;
}

/** The autosave, as the commands see it: an edit schedules a save. */
export interface SaveScheduler {
  schedule(): void;
}

/** Selects and shows: the common end of a command that changed the events on screen. */
export function showEvents(state: AppState, display: Display, selected: number, armed: boolean): void {
  state.setSelection(selected, armed);
  display.showEvents();
}
