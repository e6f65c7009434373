// "Find me a bs360-indy": a half-pipe hit's code as a search target. A run's distance from it counts
// the spin off the code's, the wrong direction, the grab missing, wrong or extra (these weigh most),
// and a landing that is not riding away; below 1 only when the judge calls the hit the code and the
// rider rides away. The search starts from the preset nearest in
// direction, spin and grab, its grab made the code's (the palette's grab front for an indy or a
// frontside grab, grab back for a melon; a landing press in its place for a code without one), or,
// with no preset, from the take on screen.
import type { Motion } from '../../model/motion';
import type { FindTarget } from '../sport';
import { nearestPresets } from '../nearestPresets';
import { parseHalfpipeCode, type GrabName, type HalfpipeVerdict } from './halfpipeJudge';

/** The palette's grab buttons (palettes/halfpipe.json) and the grabs they make. */
const GRAB_BUTTONS = ['grab-front', 'grab-back'];
const BUTTON_OF: Partial<Record<GrabName, string>> = { indy: 'grab-front', 'frontside grab': 'grab-front', melon: 'grab-back' };

/** The landing's part of a run's distance: riding away 0, a hand drag from 1 and a fall from 2, each
 *  nearer by how square the board came down and how little it rolled onto an edge (a fall that was
 *  nearly ridden away is nearer than one on the back: without that, every fall scores the same and
 *  a local search has nothing to climb); in the air at the record's end, or too late to judge, 4. */
function landingDistance(v: HalfpipeVerdict): number {
  if (v.landing === 'riding away') return 0;
  if (!v.landing) return 4;
  const square = Math.min(1, (v.touchdownMisalignmentDeg ?? 90) / 90) + Math.min(1, Math.abs(v.landingRollDeg ?? 90) / 90);
  return (v.landing === 'hand drag' ? 1 : 2) + square / 2;
}

/** How many landing-distances one unit of the code's own distance weighs: a run with the right spin
 *  and grab that falls is nearer than a landed run of another code (the search keeps the stunt and
 *  then works on its landing; the other way round it must change the spin without losing the
 *  landing, which it did not find in seven 300 s searches). */
const CODE_WEIGHT = 6;

export function hitDistance(v: HalfpipeVerdict, want: NonNullable<ReturnType<typeof parseHalfpipeCode>>): number {
  // The spin's error, continuous (the code is right within 90° either way).
  let code = Math.abs(Math.abs(v.spinExactDeg) - want.spinDeg) / 180;
  if (want.spinDeg > 0 && v.direction !== want.direction) code += 2;
  if (want.grab !== (v.grab?.name ?? null)) code += want.grab ? 1 : 0.5;
  return CODE_WEIGHT * code + landingDistance(v);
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
      const nearest = nearestPresets(presets, (code) => {
        const have = parseHalfpipeCode(code);
        // A grab can be swapped or dropped but not added (when would it be pressed?): a code with a
        // grab starts from a grabbed preset if there is one.
        const grab = !have ? 0 : have.grab === want.grab ? 0 : want.grab && !have.grab ? 3 : 0.5;
        return have && (have.direction === want.direction ? 0 : 2) + Math.abs(have.spinDeg - want.spinDeg) / 180 + grab;
      });
      const button = want.grab ? BUTTON_OF[want.grab] : undefined;
      // Without a grab in the code, the grab press becomes a landing press at its time: the knees
      // still come up as for the grab (the flight's shape and its landing stay near the preset's),
      // the hands stay off the board. Dropping the press instead left the legs straight and the
      // searches from there never landed.
      return nearest.map((m) => ({
        ...m, name: `${code} (found)`,
        events: m.events.map((e) => (!GRAB_BUTTONS.includes(e.action) ? e : { ...e, action: want.grab ? (button ?? e.action) : 'landing' })),
      }));
    },
  };
}
