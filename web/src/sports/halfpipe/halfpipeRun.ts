// The half-pipe judge on a recorded run: the scene's adapter (body indices by name, the stance, the
// coping's height and the pipe's downhill direction from the scene's data) and the one sampling
// rule of sports/record.ts.
import type { SceneBundle } from '../../model/bundle';
import { sampleRecord, type RunRecord } from '../record';
import { judgeHalfpipe, type HalfpipeInfo, type HalfpipeVerdict } from './halfpipeJudge';

/**
 * The coping is read from the scene's drawn lip lines (a sweep static's `lines`: one polyline per
 * wall top, world coordinates): at a point, the height of the nearer wall's line at that z, linear
 * between its points. The pipe's downhill direction is the lines' own, first point to last.
 */
export function halfpipeInfo(bundle: SceneBundle): HalfpipeInfo {
  const lines = bundle.scene.statics.flatMap((s) => (s.shape === 'mesh' && s.lines ? s.lines : []));
  if (lines.length === 0) throw new Error(`scene ${bundle.scene.id}: the half-pipe judge needs a static with coping lines (a sweep)`);
  const first = lines[0];
  const n = first.length / 3;
  const dx = first[3 * (n - 1)] - first[0], dz = first[3 * (n - 1) + 2] - first[2];
  const len = Math.hypot(dx, dz) || 1;
  const heightOn = (line: number[], z: number): number => {
    const m = line.length / 3;
    if (z <= line[2]) return line[1];
    for (let k = 1; k < m; k++) {
      const z0 = line[3 * (k - 1) + 2], z1 = line[3 * k + 2];
      if (z <= z1) return line[3 * (k - 1) + 1] + ((line[3 * k + 1] - line[3 * (k - 1) + 1]) * (z - z0)) / (z1 - z0 || 1);
    }
    return line[3 * (m - 1) + 1];
  };
  const meanX = lines.map((l) => l.filter((_, i) => i % 3 === 0).reduce((a, b) => a + b, 0) / (l.length / 3));
  const i = (name: string) => bundle.character.bodyIndex(name);
  return {
    body: {
      board: i('board'), pelvis: i('pelvis'), torso: i('torso'), head: i('head'), forearmL: i('forearm_l'), forearmR: i('forearm_r'),
      thighL: i('thigh_l'), thighR: i('thigh_r'), shankL: i('shank_l'), shankR: i('shank_r'), upperArmL: i('upper_arm_l'), upperArmR: i('upper_arm_r'),
    },
    stance: bundle.character.stance ?? 'regular',
    copingY(x, z) {
      let best = 0;
      for (let k = 1; k < lines.length; k++) if (Math.abs(meanX[k] - x) < Math.abs(meanX[best] - x)) best = k;
      return heightOn(lines[best], z);
    },
    downhill: [dx / len, 0, dz / len],
  };
}

export function judgeHalfpipeRecord(bundle: SceneBundle, record: RunRecord): HalfpipeVerdict | null {
  return judgeHalfpipe(sampleRecord(record), halfpipeInfo(bundle));
}
