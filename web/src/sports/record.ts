// A recorded run as every sport's judge reads it. The page's Take (a frame and a contact mask per
// step) and runMotion (a 10 ms trajectory and a contact mask per step) both provide one, and each
// judge turns it into its samples by one rule, so the page and the CLI agree by construction.
import type { SceneBundle } from '../model/bundle';
import type { RunResult } from '../sim/runMotion';
import type { RunRecord } from '../sim/runRecord';

export type { RunRecord };


/** Seconds between judge samples, and the floats per body in a sample (position 3, quaternion 4). */
export const SAMPLE_DT = 0.01;
export const SAMPLE_STRIDE = 7;

export interface RecordSample {
  t: number;
  /** Per body position and quaternion, as float32: the render frame's precision on both paths. */
  bodies: Float32Array;
  /** The bodies that touched the surroundings in any step of the 10 ms up to the sample (a sample
   *  instant alone can miss a brief touch), body i as bit i. */
  touching: number;
}

/** The one sampling rule: every 10 ms of simulated time. */
export function sampleRecord(run: RunRecord): RecordSample[] {
  const every = Math.max(1, Math.round(SAMPLE_DT / run.dt));
  const out: RecordSample[] = [];
  for (let k = 0; k <= run.steps; k += every) {
    let touching = 0;
    for (let s = Math.max(1, k - every + 1); s <= k; s++) touching |= run.touching(s);
    const pose = run.pose(k);
    const bodies = new Float32Array(run.bodyCount * SAMPLE_STRIDE);
    for (let b = 0; b < run.bodyCount; b++)
      for (let i = 0; i < SAMPLE_STRIDE; i++) bodies[b * SAMPLE_STRIDE + i] = pose[b * run.stride + i];
    out.push({ t: k * run.dt, bodies, touching });
  }
  return out;
}

/** The bodies in a contact mask. */
export function bodiesIn(mask: number): number[] {
  const out: number[] = [];
  for (let i = 0; mask >>> i; i++) if ((mask >>> i) & 1) out.push(i);
  return out;
}

/** A runMotion result recorded with its trajectory, as a record; null without one. */
export function recordOfRun(bundle: SceneBundle, result: RunResult): RunRecord | null {
  if (!result.trajectory || !result.touching) return null;
  const every = Math.round(result.trajectoryDt / bundle.scene.physics.dt);
  const frames = result.trajectory;
  return {
    dt: bundle.scene.physics.dt,
    steps: (frames.length - 1) * every,
    bodyCount: bundle.character.bodies.length,
    pose: (k) => frames[k / every].bodies.flat(),
    stride: 13,
    touching: (k) => result.touching![k],
  };
}
