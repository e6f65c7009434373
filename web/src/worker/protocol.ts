// The page <-> simulation worker protocol. Every message is a plain object tagged by `op`; both
// directions are discriminated unions, so a switch over `msg.op` is checked for exhaustiveness.
//
// Frames ping-pong: the worker answers each `step` with exactly one `frame` (cause 'step') whose
// pose buffer is transferred to the page; the page hands a buffer it no longer needs back with its
// next `step`, so in steady state nothing is allocated per frame. The worker may also send frames on
// its own after load/reset/restore (cause other than 'step'); those do not answer a step.
import type { Motion, MotionEvent } from '../model/motion';
import type { EntryMetrics } from '../sim/SimCore';

export const PROTOCOL_VERSION = 1;

// ---------------------------------------------------------------- page -> worker

export interface LoadMsg {
  op: 'load';
  sceneId: string;
  /** Absolute URL of the models folder (ends with '/'); the worker's own URL is not the page's. */
  modelsBase: string;
  /** A motion to play from t = 0; without one the take starts empty. */
  motion?: Motion;
  /** Where the motion came from, for error messages. */
  source?: string;
}

export interface StepMsg {
  op: 'step';
  /** Fixed simulation steps to advance (the worker clamps to the run's end). */
  steps: number;
  /** A spent pose buffer handed back for reuse (transferred). */
  buffer?: Float32Array;
  /** Reserved for continuous inputs (gamepad sticks, ...); unused by the action palette. */
  controls?: Float64Array;
}

export interface SetActionMsg {
  op: 'setAction';
  action: string;
  /** Press position in the button, [0,1] each; x = 0 left, y = 0 bottom. */
  x: number;
  y: number;
}

/**
 * Changes the (x, y) of a recorded event (offline adjustment, paper section 3.2). If the event has
 * already been applied, the run goes back to t = 0 so the take is resimulated with the new values.
 */
export interface EditEventMsg {
  op: 'editEvent';
  index: number;
  x: number;
  y: number;
}

/** Back to t = 0, keeping the recorded events so the take replays. */
export interface ResetMsg {
  op: 'reset';
}

export interface ClearEventsMsg {
  op: 'clearEvents';
}

export interface SnapshotMsg {
  op: 'snapshot';
  /** Echoed in the reply, to match replies to requests. */
  id: number;
}

export interface RestoreMsg {
  op: 'restore';
  bytes: Uint8Array;
}

export interface HashMsg {
  op: 'hash';
  id: number;
}

export type ToWorker = LoadMsg | StepMsg | SetActionMsg | EditEventMsg | ResetMsg | ClearEventsMsg | SnapshotMsg | RestoreMsg | HashMsg;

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

export type FrameCause = 'step' | 'load' | 'reset' | 'restore';

export interface FrameMsg {
  op: 'frame';
  cause: FrameCause;
  /** 7 floats per body (px py pz qx qy qz qw), character body order. Transferred. */
  poses: Float32Array;
  time: number;
  stepCount: number;
  finished: boolean;
  /** Present when the entry metrics changed since the last frame (or after load/reset/restore). */
  metrics?: EntryMetrics;
}

export interface EventsMsg {
  op: 'events';
  events: MotionEvent[];
  /** The event a setAction just recorded. */
  added?: MotionEvent;
  /** The index an editEvent just changed. */
  edited?: number;
  /** The edit went back to t = 0 (a reset frame follows). */
  rewound?: boolean;
}

export interface FinishedMsg {
  op: 'finished';
  stateHash: string;
  time: number;
  stepCount: number;
  blownUp: boolean;
  metrics: EntryMetrics;
}

export interface SnapshotReplyMsg {
  op: 'snapshot';
  id: number;
  /** Transferred. */
  bytes: Uint8Array;
  time: number;
  stepCount: number;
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
  /** Anything else the simulation refused (bad action, bad snapshot, ...). */
  | 'sim'
  /** A message the worker did not understand or could not serve now. */
  | 'protocol';

export interface ErrorMsg {
  op: 'error';
  kind: ErrorKind;
  message: string;
  /** True when this worker cannot continue (restart it). */
  fatal: boolean;
}

export type FromWorker = ReadyMsg | FrameMsg | EventsMsg | FinishedMsg | SnapshotReplyMsg | HashReplyMsg | ErrorMsg;

// ---------------------------------------------------------------- transport

/** The least of a Worker, a worker's `self` or a MessagePort that the protocol needs. */
export interface Endpoint {
  postMessage(message: unknown, transfer: Transferable[]): void;
  addEventListener(type: 'message', listener: (ev: MessageEvent) => void): void;
}

/** Safety cap on one step request, whatever the page asks. */
export const MAX_STEPS_PER_REQUEST = 20_000;
