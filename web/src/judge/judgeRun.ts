// Judges a run of a diving scene from its 10 ms trajectory (runMotion's export).
import type { SceneBundle } from '../model/bundle';
import type { RunResult } from '../sim/runMotion';
import { judgeDive, type DiveVerdict, type JudgeBodies, type JudgeSample } from './diveJudge';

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

/** The verdict on a diving run, or null when the scene has no water or the dive never left. */
export function judgeRun(bundle: SceneBundle, result: RunResult): DiveVerdict | null {
  const water = bundle.scene.water;
  if (!water || !result.trajectory) return null;
  const touch = result.entry?.firstTouch;
  const samples: JudgeSample[] = result.trajectory.map((f) => ({
    t: f.t,
    onPlatform: f.touching.length > 0,
    inWater: touch !== undefined && f.t >= touch,
    bodies: f.bodies.flat(),
  }));
  return judgeDive({ samples, stride: 13, bodies: judgeBodies(bundle), outward: water.outward, entryCost: result.entry?.cost, entryAngleDeg: result.entry?.angleAtTouchDeg });
}
