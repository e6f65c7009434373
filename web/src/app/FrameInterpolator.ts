// The last two frames the worker sent (the take's poses and, after an optimization, the ghost's),
// and the interpolation between them: the view is drawn between the previous and the current frame
// by how far the wall clock has gone into the current frame's interval, so playback looks smooth
// at any speed. A jump (load, seek, edit, retime) is never interpolated across.
// No allocation per frame: the two buffers ping-pong, the one let go goes back to the worker.
// DOM-free (tests/frameInterpolator.test.ts).

/** Where pose buffers the page is done with go back (SimClient: to the worker with the next step). */
export interface BufferRecycler {
  recycle(buffer: Float32Array): void;
  recycleGhost(buffer: Float32Array): void;
}

/** What the frames are drawn on (SceneView). */
export interface PoseTarget {
  setPoses(a: Float32Array, b: Float32Array, alpha: number): void;
  setGhostPoses(a: Float32Array, b: Float32Array, alpha: number): void;
}

export class FrameInterpolator {
  private prev: Float32Array | null = null;
  private curr: Float32Array | null = null;
  private gPrev: Float32Array | null = null;
  private gCurr: Float32Array | null = null;
  private prevT = 0;
  private currT = 0;
  /** Arrival times (ms) of the two frames. */
  private prevArrival = 0;
  private currArrival = 0;
  /** Frames received since the page started. */
  received = 0;
  /** Something moved since the view was last posed (an idle paused view is not redrawn). */
  private stale = true;

  constructor(private readonly recycler: BufferRecycler) {}

  /** Take time (s) of the latest frame. */
  get time(): number {
    return this.currT;
  }
  get hasFrame(): boolean {
    return this.curr !== null;
  }
  get hasGhost(): boolean {
    return this.gCurr !== null;
  }

  /** A frame from the worker. `jump`: not a plain step forward (no interpolation across it). */
  receive(poses: Float32Array, ghost: Float32Array | null, time: number, jump: boolean, nowMs: number): void {
    if (this.prev) this.recycler.recycle(this.prev);
    this.prev = this.curr;
    this.curr = poses;
    if (this.gPrev) this.recycler.recycleGhost(this.gPrev);
    this.gPrev = this.gCurr;
    this.gCurr = ghost;
    if (!this.gCurr && this.gPrev) {
      this.recycler.recycleGhost(this.gPrev);
      this.gPrev = null;
    }
    this.received++;
    this.stale = true;
    if (jump || !this.prev || this.prev.length !== this.curr.length) {
      if (this.prev && this.prev.length === this.curr.length) this.prev.set(this.curr);
      else this.prev = null;
      if (this.gPrev && this.gCurr && this.gPrev.length === this.gCurr.length) this.gPrev.set(this.gCurr);
      this.prevT = this.currT = time;
      this.prevArrival = this.currArrival = nowMs;
    } else {
      this.prevT = this.currT;
      this.currT = time;
      this.prevArrival = this.currArrival;
      this.currArrival = nowMs;
    }
  }

  /** How far (0..1) the view is from the previous frame to the current one at `nowMs`. */
  alpha(nowMs: number): number {
    let alpha = 1;
    if (this.currArrival > this.prevArrival) alpha = Math.min(1, (nowMs - this.currArrival) / (this.currArrival - this.prevArrival));
    return alpha < 0 ? 0 : alpha;
  }

  /** The take time shown at `alpha` (the playhead). */
  shownTime(alpha: number): number {
    return this.prevT + (this.currT - this.prevT) * alpha;
  }

  /**
   * The take time at wall time `atMs` (a key's instant): between the last two frames, interpolated
   * as the view shows it; once the view has reached the newest frame and waits for the next, on at
   * the playback `speed` (take seconds per wall second), at most `maxAhead` s of take time past it.
   * So two key presses between drawn frames get two times, even on a slow renderer.
   */
  timeAt(atMs: number, speed: number, maxAhead: number): number {
    const a = this.alpha(atMs);
    const t = this.shownTime(a);
    if (a < 1 || speed <= 0) return t;
    const reached = this.currArrival + Math.max(0, this.currArrival - this.prevArrival);
    return t + Math.min(maxAhead, Math.max(0, ((atMs - reached) / 1000) * speed));
  }

  /** Poses `target` at `alpha` when something moved since the last call. */
  pose(target: PoseTarget, alpha: number, showGhost: boolean): void {
    if (!this.curr || !this.stale) return;
    target.setPoses(this.prev ?? this.curr, this.curr, alpha);
    if (showGhost && this.gCurr) target.setGhostPoses(this.gPrev ?? this.gCurr, this.gCurr, alpha);
    this.stale = alpha < 1;
  }

  /** The view must be posed again (e.g. the ghost was switched on or off). */
  invalidate(): void {
    this.stale = true;
  }

  /** Forgets the frames (a fresh worker owns no buffers of ours). */
  clear(): void {
    this.prev = this.curr = this.gPrev = this.gCurr = null;
  }
}
