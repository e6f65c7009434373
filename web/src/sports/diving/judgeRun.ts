// The dive judge on a recorded run: what the diving module, the page's Take (through it) and the
// CLI call, so page and CLI agree by construction.
import type { SceneBundle } from '../../model/bundle';
import type { RunResult } from '../../sim/runMotion';
import type { EntryMetrics } from '../../sim/SimCore';
import { recordOfRun, type RunRecord } from '../record';
import { judgeDive, type DiveVerdict, type JudgeBodies } from './diveJudge';
import { JUDGE_STRIDE, judgeSamples } from './samples';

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

/** The verdict on a recorded run of a diving scene; null without water or a take-off. */
export function judgeRecord(bundle: SceneBundle, record: RunRecord, entry: EntryMetrics | undefined): DiveVerdict | null {
  const water = bundle.scene.water;
  if (!water) return null;
  return judgeDive({
    samples: judgeSamples(record, entry?.firstTouch), stride: JUDGE_STRIDE, bodies: judgeBodies(bundle), outward: water.outward,
    // The entry cost only once its window has closed (the upper body under water).
    entryCost: entry?.submerged !== undefined ? entry.cost : undefined,
    entryAngleDeg: entry?.angleAtTouchDeg,
  });
}

/** The verdict on a runMotion result recorded with its trajectory. */
export function judgeRun(bundle: SceneBundle, result: RunResult): DiveVerdict | null {
  const record = recordOfRun(bundle, result);
  return record ? judgeRecord(bundle, record, result.entry) : null;
}
