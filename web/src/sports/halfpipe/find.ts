// "Find me a bs360-indy": a half-pipe hit's code as a search target. A run's distance from it counts
// the spin off the code's (90° either way still rounds to it), the wrong direction, the grab
// missing, wrong or extra, and a landing that is not riding away; below 1 only when the judge calls
// the hit the code and the rider rides away. The search starts from the preset nearest in
// direction, spin and grab, or, with none, from the take on screen.
import type { Motion } from '../../model/motion';
import type { FindTarget } from '../sport';
import { parseHalfpipeCode, type HalfpipeVerdict } from './halfpipeJudge';

const LANDING_COST = { 'riding away': 0, 'hand drag': 2, fall: 4 } as const;

export function hitDistance(v: HalfpipeVerdict, want: NonNullable<ReturnType<typeof parseHalfpipeCode>>): number {
  let d = Math.max(0, Math.abs(Math.abs(v.spinExactDeg) - want.spinDeg) - 90) / 90;
  if (want.spinDeg > 0 && v.direction !== want.direction) d += 2;
  if (want.grab !== (v.grab?.name ?? null)) d += want.grab ? 2 : 1;
  d += v.landing ? LANDING_COST[v.landing] : 5;
  return d;
}

export function hitTarget(code: string): FindTarget<HalfpipeVerdict> | null {
  const want = parseHalfpipeCode(code);
  if (!want) return null;
  return {
    code,
    score(v) {
      if (!v) return 100;
      // Called the code and riding away: nearer the squarer the touchdown.
      if (v.code === code && v.landing === 'riding away') return Math.min(0.99, (v.touchdownMisalignmentDeg ?? 0) / 100);
      return 1 + hitDistance(v, want);
    },
    seed(presets) {
      let best: { motion: Motion; distance: number } | null = null;
      for (const p of presets) {
        const have = p.code ? parseHalfpipeCode(p.code) : undefined;
        if (!have) continue;
        const distance = (have.direction === want.direction ? 0 : 2) + Math.abs(have.spinDeg - want.spinDeg) / 180 + (have.grab === want.grab ? 0 : 1);
        if (!best || distance < best.distance) best = { motion: p.motion, distance };
      }
      return best && { ...best.motion, name: `${code} (found)` };
    },
  };
}
