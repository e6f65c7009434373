// "Find me a bs360-indy": a half-pipe hit's code as a search target. A run's distance from it counts
// the spin off the code's (90° either way still rounds to it), the wrong direction, the grab
// missing, wrong or extra, and a landing that is not riding away; below 1 only when the judge calls
// the hit the code and the rider rides away. The search starts from the preset nearest in
// direction, spin and grab, its grab made the code's (the palette's grab front for an indy or a
// frontside grab, grab back for a melon; none for a code without one), or, with no preset, from
// the take on screen.
import type { Motion } from '../../model/motion';
import type { FindTarget } from '../sport';
import { parseHalfpipeCode, type GrabName, type HalfpipeVerdict } from './halfpipeJudge';

/** The palette's grab buttons (palettes/halfpipe.json) and the grabs they make. */
const GRAB_BUTTONS = ['grab-front', 'grab-back'];
const BUTTON_OF: Partial<Record<GrabName, string>> = { indy: 'grab-front', 'frontside grab': 'grab-front', melon: 'grab-back' };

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
        // A grab can be swapped or dropped but not added (when would it be pressed?): a code with a
        // grab starts from a grabbed preset if there is one.
        const grab = have.grab === want.grab ? 0 : want.grab && !have.grab ? 3 : 0.5;
        const distance = (have.direction === want.direction ? 0 : 2) + Math.abs(have.spinDeg - want.spinDeg) / 180 + grab;
        if (!best || distance < best.distance) best = { motion: p.motion, distance };
      }
      if (!best) return null;
      const button = want.grab ? BUTTON_OF[want.grab] : undefined;
      const events = best.motion.events.flatMap((e) => {
        if (!GRAB_BUTTONS.includes(e.action)) return [e];
        if (!want.grab) return [];
        return [{ ...e, action: button ?? e.action }];
      });
      return { ...best.motion, name: `${code} (found)`, events };
    },
  };
}
