// Whether playback keeps the pace it is asked for: over windows of two seconds of wall time while
// playing, the simulated time shown against wall time x speed. A machine that cannot keep up (a
// slow phone, software WebGL) plays slower than asked; the page says so once and offers slow
// motion rather than letting it pass for real time. DOM-free (tests/paceMeter.test.ts).

/** Wall seconds a verdict is taken over. */
export const PACE_WINDOW = 2;
/** Below this share of the asked pace, playback is falling behind. */
export const PACE_SLOW = 0.85;

export class PaceMeter {
  private wall = 0;
  private sim = 0;
  private lastMs = -1;
  private lastSim = 0;
  /** The last window's share of the asked pace (1: on time); NaN before one has passed. */
  ratio = NaN;

  /** One animation frame: `simTime` shown now, `speed` asked; `playing` false resets the window. */
  tick(nowMs: number, simTime: number, speed: number, playing: boolean): void {
    if (!playing || this.lastMs < 0) {
      this.lastMs = nowMs;
      this.lastSim = simTime;
      this.wall = this.sim = 0;
      if (!playing) this.lastMs = -1;
      return;
    }
    const dWall = Math.max(0, (nowMs - this.lastMs) / 1000);
    const dSim = simTime - this.lastSim;
    this.lastMs = nowMs;
    this.lastSim = simTime;
    if (dSim < 0) return; // a seek back
    this.wall += dWall * speed;
    this.sim += dSim;
    if (this.wall >= PACE_WINDOW * speed) {
      this.ratio = this.sim / this.wall;
      this.wall = this.sim = 0;
    }
  }

  /** The last window played slower than asked. */
  get behind(): boolean {
    return this.ratio < PACE_SLOW;
  }
}
