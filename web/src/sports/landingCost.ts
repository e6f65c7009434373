// The landing cost of a run on snow, read from the core's touchdown sensor: the body axis against
// the ground's normal under the landing bodies at touchdown (rad), plus 1 when another body touched
// in the window after it (a hand drag, a back slap, a fall). Null until the window has closed.
// The timing cost of the aerials on snow and of the half-pipe.
import type { SimCore } from '../sim/SimCore';

export function touchdownLandingCost(core: SimCore): number | null {
  const t = core.touchdown();
  if (!t || !t.windowClosed) return null;
  return (t.axisErrorDeg * Math.PI) / 180 + (t.otherContact ? 1 : 0);
}
