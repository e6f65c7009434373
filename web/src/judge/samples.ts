// The one rule that turns a recorded run into the dive judge's samples, used by the page (a Take's
// per-step frames) and by the CLI (runMotion's 10 ms trajectory and per-step contacts): poses every
// 10 ms of simulated time, rounded to the render frame's float32 so both paths hand the judge the
// very same numbers, and "on the platform" when any body touched the surroundings in any step of
// the 10 ms before the sample (a sample instant alone can miss a brief touch).
import type { JudgeSample } from './diveJudge';

export const JUDGE_SAMPLE_DT = 0.01;
/** Floats per body in a judge sample: position (3) and quaternion x, y, z, w (4). */
export const JUDGE_STRIDE = 7;

export interface RunRecord {
  dt: number;
  /** Steps recorded: poses and contacts exist for steps 0..steps. */
  steps: number;
  bodyCount: number;
  /** The pose after `step` steps: per body, position then quaternion, `stride` numbers apart. */
  pose(step: number): ArrayLike<number>;
  stride: number;
  /** Whether a body touched the surroundings in step `step` (the step that ends there). */
  contact(step: number): boolean;
  /** Simulated time of the first water contact, when there was one. */
  firstWaterTouch?: number;
}

export function judgeSamples(run: RunRecord): JudgeSample[] {
  const every = Math.max(1, Math.round(JUDGE_SAMPLE_DT / run.dt));
  const samples: JudgeSample[] = [];
  for (let k = 0; k <= run.steps; k += every) {
    const t = k * run.dt;
    let onPlatform = false;
    for (let s = Math.max(1, k - every + 1); s <= k && !onPlatform; s++) onPlatform = run.contact(s);
    const pose = run.pose(k);
    const bodies = new Float32Array(run.bodyCount * JUDGE_STRIDE);
    for (let b = 0; b < run.bodyCount; b++)
      for (let i = 0; i < JUDGE_STRIDE; i++) bodies[b * JUDGE_STRIDE + i] = pose[b * run.stride + i];
    samples.push({ t, onPlatform, inWater: run.firstWaterTouch !== undefined && t >= run.firstWaterTouch, bodies });
  }
  return samples;
}
