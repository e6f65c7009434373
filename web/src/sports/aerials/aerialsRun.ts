// The aerials judge on a recorded run (the page's Take or runMotion's trajectory), by the one
// sampling rule of sports/record.ts.
import type { SceneBundle } from '../../model/bundle';
import type { RunResult } from '../../sim/runMotion';
import { bodiesIn, recordOfRun, sampleRecord, SAMPLE_STRIDE, type RunRecord } from '../record';
import { judgeAerials, type AerialsBodies, type AerialsVerdict } from './aerialsJudge';

export function aerialsBodies(bundle: SceneBundle): AerialsBodies {
  const i = (n: string) => bundle.character.bodyIndex(n);
  return {
    pelvis: i('pelvis'), torso: i('torso'), head: i('head'),
    thighs: [i('thigh_l'), i('thigh_r')], shanks: [i('shank_l'), i('shank_r')], skis: [i('ski_l'), i('ski_r')],
    forearms: [i('forearm_l'), i('forearm_r')], upperArms: [i('upper_arm_l'), i('upper_arm_r')],
  };
}

/** Over a pool (summer training), a body whose centre of mass is under the surface touches it. */
export function judgeAerialsRecord(bundle: SceneBundle, record: RunRecord): AerialsVerdict | null {
  const water = bundle.scene.water;
  const count = bundle.character.bodies.length;
  const samples = sampleRecord(record).map((s) => {
    const touching = bodiesIn(s.touching);
    if (water)
      for (let b = 0; b < count; b++)
        if (s.bodies[b * SAMPLE_STRIDE + 1] < water.surfaceY && !touching.includes(b)) touching.push(b);
    return { t: s.t, bodies: s.bodies, touching };
  });
  return judgeAerials({ samples, stride: SAMPLE_STRIDE, bodies: aerialsBodies(bundle), into: water ? 'water' : 'snow' });
}

/** The verdict on a runMotion result recorded with its trajectory. */
export function judgeAerialsRun(bundle: SceneBundle, result: RunResult): AerialsVerdict | null {
  const record = recordOfRun(bundle, result);
  return record ? judgeAerialsRecord(bundle, record) : null;
}
