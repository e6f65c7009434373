// "Find me a 207C": a dive code as a search target. A run's distance from it counts the half
// somersaults and twists off, the wrong group or position, and an entry that is not head first
// within 12° of vertical; below 1 only when the judge calls the run the code with such an entry.
// The search starts from the nearest preset, its tucks turned into pikes (or back) when the
// position differs.
import type { Motion } from '../../model/motion';
import type { FindTarget } from '../sport';
import { nearestPresets } from '../nearestPresets';
import { parseDiveCode, type DiveCodeParts } from './difficulty';
import type { DiveVerdict } from './diveJudge';

/** Degrees from vertical a found dive may enter at (the presets' authoring rule). */
export const FIND_ENTRY_DEG = 12;

/**
 * How far a dive's verdict is from a code: the somersault off the code's half turns (`rotation`, in
 * quarter turns) and the rest of the code (`code`: the wrong group 4, the wrong position 2, and the
 * half twists off). Also the authoring search's score (author.ts).
 */
export function diveCodeDistance(v: DiveVerdict, want: DiveCodeParts): { rotation: number; code: number } {
  const rotation = Math.abs(Math.abs(v.rotationDeg) - want.halfSomersaults * 180) / 90;
  let code = 0;
  if (v.baseGroup !== want.group) code += 4;
  if (v.position !== want.position) code += 2;
  code += Math.abs(Math.abs(v.twistDeg) / 180 - want.halfTwists);
  return { rotation, code };
}

export function diveTarget(code: string): FindTarget<DiveVerdict> | null {
  const want = parseDiveCode(code);
  if (!want) return null;
  const wanted = code.toUpperCase();
  return {
    code: wanted,
    score(v) {
      if (!v) return 100;
      const off = diveCodeDistance(v, want);
      let d = off.rotation + off.code;
      if (!v.entry || !v.entry.headFirst) d += 2;
      else d += Math.max(0, v.entry.angleDeg - FIND_ENTRY_DEG) / 10;
      const clean = v.entry !== null && v.entry.headFirst && v.entry.angleDeg <= FIND_ENTRY_DEG;
      return v.code === wanted && clean ? Math.min(0.99, v.entry!.angleDeg / 100) : 1 + d;
    },
    seed(presets) {
      const nearest = nearestPresets(presets, (code) => {
        const have = parseDiveCode(code);
        return have && (have.group === want.group ? 0 : 8) + Math.abs(have.halfSomersaults - want.halfSomersaults) +
          Math.abs(have.halfTwists - want.halfTwists) * 2 + (have.position === want.position ? 0 : 1);
      });
      // The position's action: a tuck for C, a pike for B (the events' times and parameters kept).
      const swap: Record<string, string> = want.position === 'B' ? { tuck: 'pike' } : want.position === 'C' ? { pike: 'tuck', 'open-pike': 'tuck' } : {};
      return nearest.map((m) => ({ ...m, name: `${wanted} (found)`, events: m.events.map((e) => ({ ...e, action: swap[e.action] ?? e.action })) }));
    },
  };
}
