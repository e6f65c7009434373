// Judges a run of an aerials scene from runMotion's 10 ms trajectory (poses and touching bodies).
import type { SceneBundle } from '../model/bundle';
import type { RunResult } from '../sim/runMotion';
import { judgeAerials, type AerialsBodies, type AerialsVerdict } from './aerialsJudge';

export function aerialsBodies(bundle: SceneBundle): AerialsBodies {
  const i = (n: string) => bundle.character.bodyIndex(n);
  return {
    pelvis: i('pelvis'), torso: i('torso'), head: i('head'),
    thighs: [i('thigh_l'), i('thigh_r')], shanks: [i('shank_l'), i('shank_r')], skis: [i('ski_l'), i('ski_r')],
    forearms: [i('forearm_l'), i('forearm_r')], upperArms: [i('upper_arm_l'), i('upper_arm_r')],
  };
}

/** The verdict on a runMotion result recorded with its trajectory; null outside aerials scenes. */
export function judgeAerialsRun(bundle: SceneBundle, result: RunResult): AerialsVerdict | null {
  if (bundle.scene.sport !== 'aerials' || !result.trajectory) return null;
  const samples = result.trajectory.map((f) => ({ t: f.t, bodies: f.bodies.flat(), touching: f.touching }));
  return judgeAerials({ samples, stride: 13, bodies: aerialsBodies(bundle) });
}
