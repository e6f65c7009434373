// A find target's starts (FindTarget.seed): the presets whose codes are nearest the wanted one.
import type { Motion } from '../model/motion';

/** The motions of the presets at the least distance (every one of them on a tie, in the presets'
 *  order); `distance` gives undefined for a code it cannot read, and such presets are skipped. */
export function nearestPresets(presets: readonly { code?: string; motion: Motion }[], distance: (code: string) => number | undefined): Motion[] {
  let least = Infinity;
  let nearest: Motion[] = [];
  for (const p of presets) {
    const d = p.code === undefined ? undefined : distance(p.code);
    if (d === undefined) continue;
    if (d < least) [least, nearest] = [d, [p.motion]];
    else if (d === least) nearest.push(p.motion);
  }
  return nearest;
}
