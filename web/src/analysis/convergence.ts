// How closely the solver met the constraints in a run, read from its 10 ms trajectory. ODE's
// QuickStep solves the joints, the servos' motor rows and the contacts by a fixed number of
// Gauss-Seidel sweeps, so a joint comes apart a little (its two bodies put the anchor in two
// places) and a push off the ground comes out weaker the fewer the sweeps. `airtime converge`
// prints these figures for several iteration counts, so the cost of fewer sweeps is measured.
import type { CharacterDef } from '../model/character';
import type { TrajectoryFrame } from '../sim/runMotion';
import { freeFlight, momentumOf } from './flightAudit';
import { norm, rotate, rotateInverse, sub, type V3 } from './geometry';

export interface JointGaps {
  /** Largest anchor separation (m) over the frames that touch the surroundings. */
  touching: number;
  /** Largest anchor separation (m) over the frames that touch nothing. */
  free: number;
  /** The joint with the largest separation overall. */
  worstJoint: string;
}

/** Each joint's anchor in its parent's and its child's body frame (from the zero pose). */
function localAnchors(character: CharacterDef) {
  return character.joints.map((j) => {
    const ends = [j.parent, j.child].map((name) => {
      const i = character.bodyIndex(name);
      const b = character.bodies[i];
      return { i, local: rotateInverse(b.quaternion, 0, sub(j.anchor, b.com)) };
    });
    return { name: j.name, ends };
  });
}

/** Where body `i` puts a point given in its own frame, in one frame of the trajectory. */
function worldPoint(bodies: readonly number[][], i: number, local: V3): V3 {
  const s = bodies[i];
  const w = rotate(s, 3, local);
  return [s[0] + w[0], s[1] + w[1], s[2] + w[2]];
}

/** The largest distance between where a joint's parent and child put its anchor. */
export function jointGaps(character: CharacterDef, frames: readonly TrajectoryFrame[]): JointGaps {
  const joints = localAnchors(character);
  const out: JointGaps = { touching: 0, free: 0, worstJoint: '' };
  let worst = -1;
  for (const f of frames) {
    const key = f.touching.length > 0 ? 'touching' : 'free';
    for (const j of joints) {
      const gap = norm(sub(worldPoint(f.bodies, j.ends[0].i, j.ends[0].local), worldPoint(f.bodies, j.ends[1].i, j.ends[1].local)));
      if (gap > out[key]) out[key] = gap;
      if (gap > worst) {
        worst = gap;
        out.worstJoint = j.name;
      }
    }
  }
  return out;
}

export interface Takeoff {
  /** The first frame of the free flight, s. */
  t: number;
  /** The centre of mass' upward speed then, m/s. */
  verticalSpeed: number;
  /** |L| about the centre of mass then, kg m^2/s. */
  momentum: number;
}

/** The state as the free flight begins (flightAudit's window: before the water, if there is one). */
export function takeoffOf(character: CharacterDef, frames: readonly TrajectoryFrame[], surfaceY: number | null): Takeoff | null {
  const window = freeFlight(character, frames, surfaceY);
  if (!window) return null;
  const f = frames[window.from];
  const m = momentumOf(character, f.bodies.flat());
  return { t: f.t, verticalSpeed: m.vcom[1], momentum: norm(m.L) };
}
