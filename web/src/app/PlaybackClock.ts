// Playback pacing: turns wall time and the speed setting into take steps to ask the worker for.
// Each animation frame adds (wall dt x speed) to an accumulator and, when no step request is in
// flight, asks for floor(accumulator / dt) steps. The wall dt and the accumulator are clamped, so a
// slow frame (or a tab that was hidden) slows playback down instead of spiralling into a backlog.
// DOM-free: the caller passes the frame's timestamp (tests/playbackClock.test.ts).

export const SPEEDS = [1, 0.5, 0.25, 0.1] as const;
export type Speed = (typeof SPEEDS)[number];
/** Wall time (s) one animation frame may account for. */
export const MAX_WALL_DT = 0.1;
/** Wall time (s) the accumulator may hold. */
export const MAX_BACKLOG_WALL = 0.15;

export class PlaybackClock {
  private acc = 0;
  private lastTick = -1;
  private speedValue: Speed = 1;
  /** The shuttle's multiplier on the speed (J/K/L pressed again: 2, 4). */
  rate = 1;

  /** @param dt the simulation step (s) */
  constructor(public dt = 0.001) {}

  get speed(): Speed {
    return this.speedValue;
  }

  /** Sets one of SPEEDS; anything else is refused (false) and the speed stays. */
  setSpeed(s: number): boolean {
    if (!SPEEDS.includes(s as Speed)) return false;
    this.speedValue = s as Speed;
    return true;
  }

  /**
   * One animation frame at `nowMs` (performance.now() time). `running`: playback is on;
   * `canRequest`: no step request is in flight. Returns how many steps to request now (0: none).
   * When not running the backlog is dropped, so playing again starts without a jump.
   */
  tick(nowMs: number, running: boolean, canRequest: boolean): number {
    const wallDt = this.lastTick < 0 ? 0 : Math.min(MAX_WALL_DT, Math.max(0, (nowMs - this.lastTick) / 1000));
    this.lastTick = nowMs;
    if (!running) {
      this.acc = 0;
      return 0;
    }
    const speed = this.speedValue * this.rate;
    this.acc = Math.min(this.acc + wallDt * speed, MAX_BACKLOG_WALL * speed + this.dt);
    if (!canRequest) return 0;
    const n = Math.floor(this.acc / this.dt + 1e-9);
    if (n <= 0) return 0;
    this.acc -= n * this.dt;
    return n;
  }
}
