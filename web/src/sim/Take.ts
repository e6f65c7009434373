// A take: one simulated run of a motion, kept as saved states every `snapshotEvery` steps, a
// render frame and a contact mask for every step. An edit resimulates from the nearest saved state
// before its first changed event instead of from zero; the playhead can scrub the whole run; the
// scene's sport judges its record() (sports/index.ts, judgeTake). A take is also played live
// (online authoring): `advance` steps it a little at a time and `press` records an event at the
// current step.
//
// A saved state at step k holds the events of step k (MotionPlayer's rule), so an edit resumes from
// the latest saved state strictly before its first changed step, and replaying the edited events
// from there gives the same bits as a run from zero.
import type { RunRecord } from './runRecord';
import type { MotionEvent } from '../model/motion';
import { FRAME_FLOATS_PER_BODY } from './abi';
import { MotionPlayer } from './MotionPlayer';
import type { EntryMetrics, SimCore } from './SimCore';

export interface TakeResult {
  steps: number;
  stateHash: string;
  blownUp: boolean;
  error?: string;
  entry?: EntryMetrics;
  /** Step the resimulation started from (0 when from the start). */
  resumedFrom: number;
}

export class Take {
  private readonly snapshots = new Map<number, Uint8Array>();
  /** frames[k]: the pose after k steps (frames[0]: before any step). */
  private readonly frames: Float32Array;
  /** touching[k]: the bodies that touched the surroundings in step k, body i as bit i. */
  private readonly touching: Int32Array;
  /** costs[k]: the entry cost integrated up to step k (replays show it as it was). */
  private readonly costs: Float64Array;
  private framesValid = 0;
  /** Step the last rewind resumed from (0: the start). */
  private resumedFrom = 0;
  /** The player holds the take's one event list (a second copy here could drift from it). */
  readonly player: MotionPlayer;
  last?: TakeResult;

  constructor(
    readonly core: SimCore,
    readonly durationSteps: number,
    readonly snapshotEvery = 50,
  ) {
    this.player = new MotionPlayer(core);
    this.frames = new Float32Array((durationSteps + 1) * core.bodyCount * FRAME_FLOATS_PER_BODY);
    this.touching = new Int32Array(durationSteps + 1);
    this.costs = new Float64Array(durationSteps + 1);
    const take = this;
    this.view = {
      dt: core.dt,
      get steps() { return take.framesValid - 1; },
      bodyCount: core.bodyCount,
      pose: (k: number) => take.frame(k),
      stride: FRAME_FLOATS_PER_BODY,
      touching: (k: number) => take.touching[k],
    };
  }

  get stride(): number {
    return this.core.bodyCount * FRAME_FLOATS_PER_BODY;
  }

  /** Steps simulated in the current take. */
  get length(): number {
    return Math.max(0, this.framesValid - 1);
  }

  get eventList(): readonly MotionEvent[] {
    return this.player.eventList;
  }

  get finished(): boolean {
    return this.player.finished(this.durationSteps);
  }

  /** Copies the pose after `step` steps into out at `at` (per-frame use: no allocation). */
  copyFrame(step: number, out: Float32Array, at = 0): void {
    const base = Math.max(0, Math.min(step, this.framesValid - 1)) * this.stride;
    for (let i = 0; i < this.stride; i++) out[at + i] = this.frames[base + i];
  }

  /** The pose after `step` steps (a view into the take: copy it to keep it). */
  frame(step: number): Float32Array {
    const k = Math.max(0, Math.min(step, this.framesValid - 1));
    return this.frames.subarray(k * this.stride, (k + 1) * this.stride);
  }

  /** The step of the first event that differs between two event lists (Infinity when equal). */
  firstDifference(a: readonly MotionEvent[], b: readonly MotionEvent[]): number {
    const n = Math.max(a.length, b.length);
    for (let i = 0; i < n; i++) {
      const x = a[i], y = b[i];
      if (!x || !y || x.action !== y.action || x.x !== y.x || x.y !== y.y || x.t !== y.t) {
        return Math.min(...[x, y].filter((e): e is MotionEvent => e !== undefined).map((e) => this.player.stepOf(e.t)));
      }
    }
    return Infinity;
  }

  /** The latest saved state at or before `step`, or -1. */
  nearestSnapshot(step: number): number {
    let best = -1;
    for (const k of this.snapshots.keys()) if (k <= step && k > best) best = k;
    return best;
  }

  /** The latest saved state strictly before `step`, to start a what-if run that changes that step. */
  stateBefore(step: number): { step: number; bytes: Uint8Array } | undefined {
    const k = this.nearestSnapshot(step - 1);
    return k < 0 ? undefined : { step: k, bytes: this.snapshots.get(k)! };
  }

  /**
   * Rewinds to the latest saved state before the first difference between the take's events and
   * `events` (to time 0 when there is none) and makes `events` the take's events. Returns the step.
   * A saved state at step k holds the events of step k, so it must come strictly before the change.
   */
  rewind(events: readonly MotionEvent[], toStart = false, changedAt = Infinity): number {
    const changed = toStart || this.framesValid <= 1 ? 0 : Math.min(changedAt, this.firstDifference(this.player.eventList, events));
    const from = Math.max(0, this.nearestSnapshot(Math.min(changed - 1, this.framesValid - 1, this.durationSteps)));
    if (from > 0) {
      this.core.loadSnapshot(this.snapshots.get(from)!);
      this.player.resume(events);
    } else this.player.start(events);
    for (const k of [...this.snapshots.keys()]) if (k > from) this.snapshots.delete(k);
    this.framesValid = from + 1;
    this.core.readFrame(this.frames, from * this.stride);
    this.costs[from] = this.core.entryCost;
    this.last = undefined;
    this.resumedFrom = from;
    return from;
  }

  /** Steps up to n steps of the take (live play), recording frames, contacts and saved states. */
  advance(n: number): void {
    const core = this.core;
    for (let i = 0; i < n && !this.player.finished(this.durationSteps); i++) {
      const step = core.stepCount;
      if (step % this.snapshotEvery === 0 && !this.snapshots.has(step)) this.snapshots.set(step, core.saveSnapshot());
      this.player.advanceRun(1, this.durationSteps);
      const k = core.stepCount;
      core.readFrame(this.frames, k * this.stride);
      this.touching[k] = core.touchingMask;
      this.costs[k] = core.entryCost;
      this.framesValid = k + 1;
    }
    if (this.player.finished(this.durationSteps) && !this.last) this.last = this.summary();
  }

  /**
   * The whole state after `step` steps of the take (a snapshot; the take is left as it was).
   * Inside the take it is recomputed from the latest saved state before `step`.
   */
  stateAt(step: number): Uint8Array {
    const core = this.core;
    const edge = core.saveSnapshot();
    const k = Math.max(0, Math.min(step, this.length));
    if (k === core.stepCount) return edge;
    const from = this.nearestSnapshot(k);
    const events = this.player.eventList;
    if (from > 0) {
      core.loadSnapshot(this.snapshots.get(from)!);
      this.player.resume(events);
    } else this.player.start(events);
    this.player.advance(k - core.stepCount);
    const state = core.saveSnapshot();
    core.loadSnapshot(edge);
    this.player.resume(events);
    return state;
  }

  /**
   * Goes on from a snapshot of this scene (taken with stateAt or SimCore.saveSnapshot): the take is
   * cut at the snapshot's step and continues live from that state with the take's events.
   */
  restore(bytes: Uint8Array): number {
    const core = this.core;
    core.loadSnapshot(bytes);
    const k = core.stepCount;
    if (k > this.durationSteps) throw new RangeError(`the snapshot is at step ${k}, past this run's end (${this.durationSteps})`);
    for (const key of [...this.snapshots.keys()]) if (key >= k) this.snapshots.delete(key);
    this.player.resume(this.player.eventList);
    this.framesValid = k + 1;
    core.readFrame(this.frames, k * this.stride);
    this.costs[k] = core.entryCost;
    this.last = undefined;
    this.resumedFrom = k;
    return k;
  }

  /**
   * Drives the take live with the channels' values (stick positions, by the palette's channel
   * order) from `step` (default: the live edge). Driving inside the take cuts it there: the events
   * and control changes after that step are dropped and the run goes on live from its state there.
   * Returns whether it cut.
   */
  drive(values: ArrayLike<number>, step = this.length): boolean {
    const k = Math.max(0, Math.min(step, this.length));
    const cut = k < this.core.stepCount;
    if (cut) this.cutAt(k);
    this.player.drive(values);
    this.last = undefined;
    return cut;
  }

  /** Cuts the take after `step`: later events and control changes are dropped, the state is `step`'s. */
  cutAt(step: number): void {
    const kept = this.player.eventList.filter((e) => this.player.stepOf(e.t) <= step);
    this.player.controls.truncateAfter(step);
    // The state at `step` holds that step's events and changes, so a saved state there is valid.
    this.rewind(kept, false, step + 1);
    if (this.length < step) this.advance(step - this.length);
  }

  /** The take's events with a press at `step` added (after the events due there); the take is unchanged. */
  withPress(action: string, x: number, y: number, step: number): { events: MotionEvent[]; event: MotionEvent; index: number } {
    const event = { t: Number((step * this.core.dt).toFixed(6)), action, x, y };
    const events = this.player.eventList.map((e) => ({ ...e }));
    const index = this.player.insertionIndex(events, step);
    events.splice(index, 0, event);
    return { events, event, index };
  }

  /**
   * Records a palette press at `step` (default: the live edge) and goes on live from there: a press
   * inside the take cuts it at that step (the user pressed on a frame the simulation had passed).
   */
  press(action: string, x: number, y: number, step = this.length): { event: MotionEvent; index: number } {
    const k = Math.max(0, Math.min(step, this.length));
    if (k === this.core.stepCount) {
      // At the live edge: append in place and apply at once, nothing to resimulate. The frame is
      // read again: at step 0 a press that places the character moves it.
      const index = this.player.insertionIndex(this.player.eventList, k);
      const event = this.player.press(action, x, y);
      this.core.readFrame(this.frames, k * this.stride);
      this.last = undefined;
      return { event, index };
    }
    const { events, event, index } = this.withPress(action, x, y, k);
    this.rewind(events);
    if (this.length < k) this.advance(k - this.length);
    return { event, index };
  }

  /** Simulates `events` to the end of the run, from the latest saved state that is still valid. */
  simulate(events: readonly MotionEvent[]): TakeResult {
    if (this.last && this.firstDifference(this.player.eventList, events) === Infinity) return this.last;
    this.rewind(events);
    this.advance(this.durationSteps);
    return this.last ?? this.summary();
  }

  /** The take as it stands, finished or not (a take driven live is simulated as it goes). */
  summaryNow(): TakeResult {
    return this.summary();
  }

  private summary(): TakeResult {
    const core = this.core;
    return {
      steps: core.stepCount,
      stateHash: core.stateHash(),
      blownUp: core.blownUp,
      error: core.blowUpMessage() ?? undefined,
      entry: core.bundle.scene.water ? core.entryMetrics() : undefined,
      resumedFrom: this.resumedFrom,
    };
  }

  /** The entry cost integrated up to `step` of the take (rad*s). */
  entryCostAt(step: number): number {
    return this.costs[Math.max(0, Math.min(step, this.framesValid - 1))];
  }

  /** The simulated part of the take as a recorded run (what a sport's judge reads: sports/index.ts
   *  judgeTake): one live view, made once, so the HUD can read it every frame without allocating. */
  record(): RunRecord {
    return this.view;
  }

  private readonly view: RunRecord;
}
