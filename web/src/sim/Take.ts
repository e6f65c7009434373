// A take: one simulated run of a motion, kept as saved states every `snapshotEvery` steps and a
// render frame for every step, so that an edit resimulates from the nearest saved state before
// its first changed event instead of from zero, and the playhead can scrub the whole run.
// Snapshots are states "before the events of their step" (MotionPlayer's rule), so resuming
// from one and replaying the edited events gives the same bits as a run from zero.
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
  /** frames[k] is the pose after k steps (frames[0]: before any step). */
  private frames: Float32Array;
  private framesValid = 0;
  readonly player: MotionPlayer;
  events: MotionEvent[] = [];
  last?: TakeResult;

  constructor(
    readonly core: SimCore,
    readonly durationSteps: number,
    readonly snapshotEvery = 50,
  ) {
    this.player = new MotionPlayer(core);
    this.frames = new Float32Array((durationSteps + 1) * core.bodyCount * FRAME_FLOATS_PER_BODY);
  }

  get stride(): number {
    return this.core.bodyCount * FRAME_FLOATS_PER_BODY;
  }

  /** Number of steps simulated in the current take. */
  get length(): number {
    return Math.max(0, this.framesValid - 1);
  }

  /** The pose after `step` steps (a view: copy it to keep it). */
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
        const steps = [x, y].filter(Boolean).map((e) => this.player.stepOf(e!.t));
        return Math.min(...steps);
      }
    }
    return Infinity;
  }

  /** The latest saved state at or before `step`, if any. */
  nearestSnapshot(step: number): number {
    let best = -1;
    for (const k of this.snapshots.keys()) if (k <= step && k > best) best = k;
    return best;
  }

  /**
   * Simulates `events` to the end of the run, reusing the saved states of the previous take up to
   * the first event that changed. Returns the run's figures.
   */
  simulate(events: readonly MotionEvent[]): TakeResult {
    const core = this.core;
    const changed = this.last ? this.firstDifference(this.events, events) : 0;
    if (this.last && changed === Infinity) return this.last;
    const from = this.nearestSnapshot(Math.min(changed, this.durationSteps));
    if (from > 0) core.loadSnapshot(this.snapshots.get(from)!);
    else core.reset();
    const resumedFrom = Math.max(0, from);
    // States after the resume point belong to the old events.
    for (const k of [...this.snapshots.keys()]) if (k > resumedFrom) this.snapshots.delete(k);
    this.events = events.map((e) => ({ ...e }));
    this.player.setEvents(this.events);
    this.framesValid = resumedFrom + 1;
    core.readFrame(this.frames.subarray(resumedFrom * this.stride, (resumedFrom + 1) * this.stride));
    const total = this.durationSteps;
    while (!this.player.finished(total)) {
      const step = core.stepCount;
      if (step % this.snapshotEvery === 0 && !this.snapshots.has(step)) this.snapshots.set(step, core.saveSnapshot());
      this.player.advanceRun(1, total);
      core.readFrame(this.frames.subarray(core.stepCount * this.stride, (core.stepCount + 1) * this.stride));
      this.framesValid = core.stepCount + 1;
    }
    this.last = {
      steps: core.stepCount,
      stateHash: core.stateHash(),
      blownUp: core.blownUp,
      error: core.blownUp ? core.lastError() : undefined,
      entry: core.bundle.scene.water ? core.entryMetrics() : undefined,
      resumedFrom,
    };
    return this.last;
  }

  /** The saved state to start a what-if run from (e.g. an optimization sample): bytes and step. */
  stateBefore(step: number): { step: number; bytes: Uint8Array } | undefined {
    const k = this.nearestSnapshot(step);
    return k < 0 ? undefined : { step: k, bytes: this.snapshots.get(k)! };
  }
}
