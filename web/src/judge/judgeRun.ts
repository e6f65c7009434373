// Judges a run of a diving scene from what runMotion recorded (its 10 ms trajectory and per-step
// contacts), through the same sampling rule the page's Take uses.
import type { SceneBundle } from '../model/bundle';
import type { RunResult } from '../sim/runMotion';
import type { EntryMetrics } from '../sim/SimCore';
import { judgeDive, type DiveVerdict, type JudgeBodies } from './diveJudge';
import { JUDGE_STRIDE, judgeSamples, type RunRecord } from './samples';

export function judgeBodies(bundle: SceneBundle): JudgeBodies {
  const i = (n: string) => bundle.character.bodyIndex(n);
  return {
    pelvis: i('pelvis'),
    torso: i('torso'),
    head: i('head'),
    thighs: [i('thigh_l'), i('thigh_r')],
    shanks: [i('shank_l'), i('shank_r')],
    feet: [i('foot_l'), i('foot_r')],
  };
}

/**
 * The verdict on a recorded run of a diving scene: what both the page (a Take) and the CLI (a
 * RunResult) call, so they agree by construction. Null outside diving scenes or when the diver
 * never left the platform.
 */
export function judgeRecord(bundle: SceneBundle, record: Omit<RunRecord, 'firstWaterTouch'>, entry: EntryMetrics | undefined): DiveVerdict | null {
  const water = bundle.scene.water;
  if (!water) return null;
  const samples = judgeSamples({ ...record, firstWaterTouch: entry?.firstTouch });
  return judgeDive({
    samples, stride: JUDGE_STRIDE, bodies: judgeBodies(bundle), outward: water.outward,
    // The entry cost only once its window has closed (the upper body under water).
    entryCost: entry?.submerged !== undefined ? entry.cost : undefined,
    entryAngleDeg: entry?.angleAtTouchDeg,
  });
}

/** The verdict on a runMotion result recorded with its trajectory. */
export function judgeRun(bundle: SceneBundle, result: RunResult): DiveVerdict | null {
  if (!result.trajectory || !result.contacts) return null;
  const dt = bundle.scene.physics.dt;
  const every = Math.round(result.trajectoryDt / dt);
  const frames = result.trajectory;
  return judgeRecord(bundle, {
    dt,
    steps: (frames.length - 1) * every,
    bodyCount: bundle.character.bodies.length,
    pose: (k) => frames[k / every].bodies.flat(),
    stride: 13,
    contact: (k) => result.contacts![k] === 1,
  }, result.entry);
}
