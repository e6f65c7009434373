// The page <-> simulation worker protocol. Every message is a plain object tagged by `op`; both
// directions are discriminated unions, so a switch over `msg.op` is checked for exhaustiveness.
//
// The worker holds one Take (sim/Take.ts): the current run, kept as saved states every 50 steps and
// one pose per step. A playhead walks through it:
//   - `step` moves the playhead forward. Inside the simulated part of the take that is a replay of
//     recorded poses; past its end (a live run that is not finished yet) the take is simulated on.
//   - `seek` puts the playhead anywhere in the simulated part (scrubbing).
//   - `setEvents` replaces the events (an edit, undo, redo, an optimization): the take is
//     resimulated from the latest saved state before the first changed event, to the end, as fast
//     as possible; the playhead stays where it was.
//   - `setAction` records an event (a palette press) at the playhead. Live (`live: true`, while playing) the take is cut
//     there and goes on live; otherwise (paused) the event is inserted and the take resimulated.
//
// Frames ping-pong: the worker answers each `step` with exactly one `frame` (cause 'step') whose
// pose buffers are transferred to the page; the page hands buffers it no longer needs back with its
// next `step`, so in steady state nothing is allocated per frame. Other frames (load, seek, ...) do
// not answer a step.
import type { Motion, MotionEvent } from '../model/motion';
import type { HudItem, Verdict } from '../sports/sport';
import type { EntryMetrics } from '../sim/SimCore';
import type { EdgeTrack } from '../analysis/edgeTracks';
import type { Splash } from '../analysis/waterSplash';
import type { OverlayTrack } from '../analysis/overlays';
import type { TrajectoryDoc } from '../exports/trajectory';
import type { ProbeTrack } from '../analysis/probeTrack';

export const PROTOCOL_VERSION = 2;

// ---------------------------------------------------------------- page -> worker

export interface LoadMsg {
  op: 'load';
  sceneId: string;
  /** Absolute URL of the models folder (ends with '/'); the worker's own URL is not the page's. */
  modelsBase: string;
  /** The motion to simulate; without one the take starts empty. */
  motion?: Motion;
  /** Where the motion came from, for error messages. */
  source?: string;
  /** Echoed in the `take` reply. */
  rev?: number;
}

export interface StepMsg {
  op: 'step';
  /** Fixed simulation steps to move the playhead (clamped to the run's end). */
  steps: number;
  /** A spent pose buffer handed back for reuse (transferred). */
  buffer?: Float32Array;
  /** A spent ghost pose buffer handed back for reuse (transferred). */
  ghostBuffer?: Float32Array;
  /**
   * Driving (a palette with channels: a gamepad ride): each channel's value in [-1, 1], by
   * the palette's channel order, from the playhead on. Inside the take this cuts it at the
   * playhead and goes on live. Absent: a replay of what the take holds.
   */
  controls?: Float64Array;
}

export interface SeekMsg {
  op: 'seek';
  /** Playhead step; clamped to the simulated part of the take. */
  step: number;
}

export interface SetEventsMsg {
  op: 'setEvents';
  events: MotionEvent[];
  /** Echoed in the `take` reply, so the page can tell which edit a result belongs to. */
  rev: number;
  /** Keep the take before this edit as the ghost (after an optimization); otherwise the ghost is dropped. */
  ghost?: boolean;
}

/** A palette press: the action with its (x, y), applied at the playhead's simulation time. */
export interface SetActionMsg {
  op: 'setAction';
  action: string;
  /** Press position in the button, [0,1] each; x = 0 left, y = 0 bottom. */
  x: number;
  y: number;
  /** True while playing: cut the take at the playhead and go on live. False: insert and resimulate. */
  live: boolean;
  /**
   * The step of the frame the user saw when pressing (live presses). The worker's playhead may be
   * a request ahead of the screen; the event lands at this step, not later. Default: the playhead.
   */
  step?: number;
  rev: number;
}

/**
 * Retiming run (paper section 3.2): the take keeps only `events` (those at t = 0) and the playhead
 * goes back to 0; the page then sends each space-bar press as a live `press` of the next event.
 */
export interface RetimeMsg {
  op: 'retime';
  events: MotionEvent[];
}

/** The saved state an optimization sample starts from (Take.stateBefore). */
export interface StateBeforeMsg {
  op: 'stateBefore';
  id: number;
  step: number;
}

export interface HashMsg {
  op: 'hash';
  id: number;
}

/** Back to t = 0; the take and its events are kept (play replays them). */
export interface ResetMsg {
  op: 'reset';
}

/** The whole simulation state at the playhead, bit for bit (answered by a `snapshot`). */
export interface SnapshotMsg {
  op: 'snapshot';
  id: number;
}

/** Goes on from a snapshot: the take is cut at its step and continues live from that state. */
export interface RestoreMsg {
  op: 'restore';
  bytes: Uint8Array;
  rev: number;
}

/** Asks for the take's control track (answered by a `controls`): the page asks when it stops driving. */
export interface ControlsMsg {
  op: 'controls';
}

export type ToWorker =
  | LoadMsg | StepMsg | SeekMsg | SetEventsMsg | SetActionMsg | RetimeMsg | StateBeforeMsg | HashMsg
  | ResetMsg | SnapshotMsg | RestoreMsg | ControlsMsg;

// ---------------------------------------------------------------- worker -> page

export interface ReadyMsg {
  op: 'ready';
  protocol: number;
  sceneId: string;
  bodyCount: number;
  /** Simulation step, seconds. */
  dt: number;
  /** The run ends at this many steps (motion duration or the scene's), or earlier after entry. */
  durationSteps: number;
  events: MotionEvent[];
}

/** A take was (re)simulated to its end. */
export interface TakeMsg {
  op: 'take';
  rev: number;
  events: MotionEvent[];
  /** Steps in the take. */
  steps: number;
  stateHash: string;
  blownUp: boolean;
  error?: string;
  metrics: EntryMetrics;
  verdict: Verdict | null;
  /** The step the resimulation started from (its nearest saved state). */
  resumedFrom: number;
  /** Wall time of the resimulation, ms. */
  wallMs: number;
  /** Steps of the ghost take (0: no ghost). */
  ghostSteps: number;
  /** The tracks edged bodies (a board) left in the snow (analysis/edgeTracks.ts). */
  tracks: EdgeTrack[];
  /** Where and how the take entered the water (analysis/waterSplash.ts); null: it did not. */
  splash: Splash | null;
  /** What the physics overlays draw (analysis/overlays.ts). */
  overlay: OverlayTrack;
  /** The take's control track in the file form (model/controlTrack.ts); absent without channels. */
  controls?: Record<string, number[]>;
  /** The take runs to its end (false for a driven take, simulated as the playhead goes). */
  complete: boolean;
}

export type FrameCause = 'step' | 'load' | 'seek' | 'take' | 'retime';

export interface FrameMsg {
  op: 'frame';
  cause: FrameCause;
  /** 7 floats per body (px py pz qx qy qz qw), character body order. Transferred. */
  poses: Float32Array;
  /** The ghost take's pose at the same step, when there is a ghost. Transferred. */
  ghost?: Float32Array;
  time: number;
  stepCount: number;
  /** The playhead is at the end of a finished take. */
  finished: boolean;
  /** The playhead is replaying recorded poses (not at the live end of the take). */
  replay: boolean;
  /** Steps simulated in the take so far. */
  takeSteps: number;
  /** Present when the entry metrics at the playhead changed since the last frame. */
  metrics?: EntryMetrics;
  /** The sport's live readout at the playhead (sports' liveReadout: the gamepad mode's HUD). */
  hud?: HudItem[];
  /** Steps in the ghost take, when there is one (a ride's best earlier run, to race). */
  ghostSteps?: number;
  /** The stabilizer's force (N, world) in the step just taken, at the live edge while it acts;
   *  absent otherwise (a replay keeps no forces). */
  stabilizer?: [number, number, number];
  /** The edge model's edge angle (degrees) in the step just taken, at the live edge; absent
   *  otherwise and in scenes without an edge model (the Edge overlay's readout while driving). */
  edgeDeg?: number;
}

export interface EventsMsg {
  op: 'events';
  rev: number;
  events: MotionEvent[];
  /** The event a live press just recorded, and its index. */
  added: MotionEvent;
  index: number;
}

/** The playhead reached the end of a finished take (sent once per arrival). */
export interface FinishedMsg {
  op: 'finished';
  stateHash: string;
  time: number;
  stepCount: number;
  blownUp: boolean;
  metrics: EntryMetrics;
  verdict: Verdict | null;
  /** The take's control track in the file form; absent without channels. */
  controls?: Record<string, number[]>;
}

/** The take's control track in the file form (the answer to a `controls`). */
export interface ControlsReplyMsg {
  op: 'controls';
  controls: Record<string, number[]>;
}

export interface StateBeforeReplyMsg {
  op: 'stateBefore';
  id: number;
  /** The saved state's step (0 with no bytes: start from t = 0). */
  step: number;
  /** Transferred. */
  bytes?: Uint8Array;
}

export interface HashReplyMsg {
  op: 'hash';
  id: number;
  stateHash: string;
  time: number;
  stepCount: number;
}

export type ErrorKind =
  /** A model or motion file is invalid (message names file and field). */
  | 'model'
  /** The simulation became numerically unstable; stepping stopped. Reset recovers. */
  | 'blownUp'
  /** The wasm module aborted; the worker must be restarted (the page keeps the take). */
  | 'abort'
  /** Anything else the simulation refused (bad action, ...). */
  | 'sim'
  /** A message the worker did not understand or could not serve now. */
  | 'protocol';

export interface ErrorMsg {
  op: 'error';
  kind: ErrorKind;
  message: string;
  /** True when this worker cannot continue (restart it). */
  fatal: boolean;
  /** The request the error answers, when it carried one. */
  op2?: ToWorker['op'];
}

export interface SnapshotReplyMsg {
  op: 'snapshot';
  id: number;
  step: number;
  time: number;
  /** The state (transferred); restore it with a `restore` message. */
  bytes: Uint8Array;
}

export type FromWorker =
  | ReadyMsg | TakeMsg | FrameMsg | EventsMsg | FinishedMsg | StateBeforeReplyMsg | HashReplyMsg | SnapshotReplyMsg | ErrorMsg | ControlsReplyMsg;

// ---------------------------------------------------------------- optimization pool

/** Page -> pool worker: the shared start of one optimization (sent once per worker and run). */
export interface PoolBeginMsg {
  op: 'begin';
  run: number;
  sceneId: string;
  modelsBase: string;
  events: MotionEvent[];
  eventIndex: number;
  startStep: number;
  bytes?: Uint8Array;
  durationSteps: number;
}

/** Page -> pool worker: evaluate one sample time of the current run. */
export interface PoolSampleMsg {
  op: 'sample';
  run: number;
  index: number;
  t: number;
}

/** Page -> pool worker: simulate a whole motion and send back its trajectory (for the exports). */
export interface PoolTrajectoryMsg {
  op: 'trajectory';
  run: number;
  sceneId: string;
  modelsBase: string;
  motion: Motion;
}

/** Page -> pool worker: simulate a whole motion with the core's probe on and send back its probe
 *  track (analysis/probeTrack.ts: the overlays' contacts, balance, edge and stabilizer, and the
 *  plot panel's series). */
export interface PoolProbeMsg {
  op: 'probe';
  run: number;
  sceneId: string;
  modelsBase: string;
  motion: Motion;
}

/** Page -> pool worker: search palette presses for a named stunt (sports/find.ts). */
export interface PoolFindMsg {
  op: 'find';
  run: number;
  sceneId: string;
  modelsBase: string;
  code: string;
  /** The search begins from the nearest of these (sports/find.ts). */
  starts: Motion[];
  budget: number;
  seed: number;
}

/** Page -> pool worker: several events' times and (x, y) at once (sim/optimizeEvents.ts). */
export interface PoolEventsMsg {
  op: 'optimizeEvents';
  run: number;
  sceneId: string;
  modelsBase: string;
  events: MotionEvent[];
  indices: number[];
  startStep: number;
  bytes?: Uint8Array;
  durationSteps: number;
  iterations: number;
  range: number;
}

export type ToPool = PoolBeginMsg | PoolSampleMsg | PoolTrajectoryMsg | PoolProbeMsg | PoolFindMsg | PoolEventsMsg;

export type FromPool =
  | { op: 'ready'; run: number }
  | { op: 'cost'; run: number; index: number; cost: number | null }
  | { op: 'trajectory'; run: number; doc: TrajectoryDoc; stateHash: string }
  | { op: 'probe'; run: number; track: ProbeTrack }
  | { op: 'eventsProgress'; run: number; evaluations: number; best: number | null }
  | { op: 'eventsDone'; run: number; events: MotionEvent[]; cost: number | null; previous: number | null; evaluations: number }
  | { op: 'findBest'; run: number; evaluations: number; seconds: number; value: number; summary: string | null; motion: Motion }
  | { op: 'found'; run: number; found: boolean; evaluations: number; seconds: number; summary: string | null; motion: Motion }
  | { op: 'error'; run: number; message: string };

// ---------------------------------------------------------------- transport

/** The least of a Worker, a worker's `self` or a MessagePort that the protocol needs. */
export interface Endpoint {
  postMessage(message: unknown, transfer: Transferable[]): void;
  addEventListener(type: 'message', listener: (ev: MessageEvent) => void): void;
}

/** Safety cap on one step request, whatever the page asks. */
export const MAX_STEPS_PER_REQUEST = 20_000;
