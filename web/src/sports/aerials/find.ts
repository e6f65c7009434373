// "Find me a bLTL": an aerial jump's code as a search target. A run's distance from it counts the
// somersault turned off the code's flips (120° either way still counts the flips), the flips whose
// letter differs, each flip's twist off its letter's, and a landing that is not "landed" on the
// skis; below 1 only when the judge calls the run the code, landed. The search starts from the
// preset nearest in direction, flips and letters.
import type { Motion } from '../../model/motion';
import type { FindTarget } from '../sport';
import { nearestPresets } from '../nearestPresets';
import { AERIALS_RULES, parseJumpCode, type AerialsVerdict } from './aerialsJudge';

const LANDING_COST = { landed: 0, 'hand drag': 2, 'back slap': 3, fall: 5 } as const;
/** Each letter's twist (deg) and how far from it still reads as that letter. */
const TWIST: Record<string, [number, number]> = { L: [0, 60], T: [0, 60], P: [0, 60], H: [180, 60], F: [360, 60], dF: [720, 60] };

/**
 * How far a jump's verdict is from a code, in two parts: the flight and its landing's name
 * (`jump`: somersault beyond 120° of the code's flips, wrong letters, twists off their letters, a
 * landing that is not "landed"), and the judge's own landing terms (`landing`: the torso's tilt and
 * the turn past the judge's limits). Also the authoring search's score (author.ts).
 */
export function jumpDistance(v: AerialsVerdict, want: { direction: 'b' | 'f'; letters: readonly string[] }): { jump: number; landing: number } {
  const sign = want.direction === 'b' ? -1 : 1;
  const code = want.direction + want.letters.join('');
  let jump = Math.max(0, Math.abs(v.rotationDeg - sign * 360 * want.letters.length) - 120) / 90;
  if (v.code !== code) jump += 2 + want.letters.filter((l, i) => v.flips[i]?.letter !== l).length;
  want.letters.forEach((l, i) => {
    const [twist, band] = TWIST[l];
    jump += Math.max(0, Math.abs(Math.abs(v.flips[i]?.twistDeg ?? 0) - twist) - band) / 180;
  });
  jump += v.landing ? LANDING_COST[v.landing] : 6;
  const landing = Math.max(0, (v.touchdownTiltDeg ?? 180) - AERIALS_RULES.landingOffSkis) / 30 + Math.max(0, (v.landingTurnDeg ?? 360) - AERIALS_RULES.landingTurn) / 90;
  return { jump, landing };
}

export function jumpTarget(code: string): FindTarget<AerialsVerdict> | null {
  const want = parseJumpCode(code);
  if (!want) return null;
  const wanted = want.direction + want.letters.join('');
  return {
    code: wanted,
    score(v) {
      if (!v) return 100;
      const { jump, landing } = jumpDistance(v, want);
      const d = jump + landing;
      return v.code === wanted && v.landing === 'landed' ? Math.min(0.99, (v.touchdownTiltDeg ?? 0) / 100) : 1 + d;
    },
    seed(presets) {
      const nearest = nearestPresets(presets, (code) => {
        const have = parseJumpCode(code);
        return have && (have.direction === want.direction ? 0 : 8) + 2 * Math.abs(have.letters.length - want.letters.length) +
          want.letters.filter((l, i) => have.letters[i] !== l).length;
      });
      return nearest.map((m) => ({ ...m, name: `${wanted} (found)` }));
    },
  };
}
