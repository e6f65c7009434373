// Physics audit of a simulated run from its 10 ms trajectory (runMotion's export): angular momentum
// about the centre of mass and the centre of mass' fall through the free flight, the deepest
// overlap between segments, and the arm line as the head enters the water. The tests hold every
// preset to these, and `airtime audit` prints them as a table.
import type { CharacterDef } from '../model/character';
import type { TrajectoryFrame } from '../sim/runMotion';
import { angleBetween, cross, norm, rotate, rotateInverse, sub, type V3 } from './geometry';
import { selfOverlapMeter, type Overlap } from './selfOverlap';

const STRIDE = 13; // px py pz qx qy qz qw vx vy vz wx wy wz

export interface Momentum {
  com: V3;
  vcom: V3;
  /** Angular momentum about the centre of mass, kg m^2/s. */
  L: V3;
}

/** Whole-body momentum: L = sum of R I R^T w + m (p - c) x (v - v_c). */
export function momentumOf(character: CharacterDef, bodies: ArrayLike<number>, stride = STRIDE): Momentum {
  const n = character.bodies.length;
  let mass = 0;
  const com: V3 = [0, 0, 0], vcom: V3 = [0, 0, 0];
  for (let i = 0; i < n; i++) {
    const m = character.bodies[i].mass, o = i * stride;
    mass += m;
    for (let k = 0; k < 3; k++) {
      com[k] += m * bodies[o + k];
      vcom[k] += m * bodies[o + 7 + k];
    }
  }
  for (let k = 0; k < 3; k++) {
    com[k] /= mass;
    vcom[k] /= mass;
  }
  const L: V3 = [0, 0, 0];
  for (let i = 0; i < n; i++) {
    const b = character.bodies[i], o = i * stride;
    const r: V3 = [bodies[o] - com[0], bodies[o + 1] - com[1], bodies[o + 2] - com[2]];
    const v: V3 = [bodies[o + 7] - vcom[0], bodies[o + 8] - vcom[1], bodies[o + 9] - vcom[2]];
    const orbital = cross(r, v);
    const wb = rotateInverse(bodies, o + 3, [bodies[o + 10], bodies[o + 11], bodies[o + 12]]);
    const spin = rotate(bodies, o + 3, [wb[0] * b.inertia[0], wb[1] * b.inertia[1], wb[2] * b.inertia[2]]);
    for (let k = 0; k < 3; k++) L[k] += b.mass * orbital[k] + spin[k];
  }
  return { com, vcom, L };
}

/** Lowest point of a body's collision shape in one pose (world y). */
function lowestY(character: CharacterDef, bodies: ArrayLike<number>, i: number, stride = STRIDE): number {
  const s = character.bodies[i].shape, o = i * stride, y = bodies[o + 1];
  if (s.type === 'sphere') return y - s.radius;
  if (s.type === 'capsule') return y - Math.abs(rotate(bodies, o + 3, [0, 1, 0])[1]) * s.length / 2 - s.radius;
  const h = [s.size[0] / 2, s.size[1] / 2, s.size[2] / 2];
  const ex = [rotate(bodies, o + 3, [1, 0, 0]), rotate(bodies, o + 3, [0, 1, 0]), rotate(bodies, o + 3, [0, 0, 1])];
  return y - (h[0] * Math.abs(ex[0][1]) + h[1] * Math.abs(ex[1][1]) + h[2] * Math.abs(ex[2][1]));
}

export interface FlightWindow {
  /** First and last trajectory frame of the free flight (no contact, nothing at the water). */
  from: number;
  to: number;
}

/**
 * Free flight. Over water: from the first frame after the last contact with the surroundings that
 * comes before the water, to the last frame before any segment reaches the water surface (or the
 * end). Without water (surfaceY null): the longest run of frames that touch nothing.
 */
export function freeFlight(character: CharacterDef, frames: readonly TrajectoryFrame[], surfaceY: number | null): FlightWindow | null {
  const n = character.bodies.length;
  let wet = frames.length;
  if (surfaceY !== null) {
    wet = frames.findIndex((f) => {
      const flat = f.bodies.flat();
      for (let i = 0; i < n; i++) if (lowestY(character, flat, i) <= surfaceY) return true;
      return false;
    });
    if (wet < 0) wet = frames.length;
  }
  if (surfaceY === null) {
    // No water to end it: the flight is the longest run of frames touching nothing.
    let best: FlightWindow | null = null;
    for (let k = 0, start = -1; k <= frames.length; k++) {
      const free = k < frames.length && frames[k].touching.length === 0;
      if (free && start < 0) start = k;
      if (!free && start >= 0) {
        if (k - 1 - start >= 2 && (!best || k - 1 - start > best.to - best.from)) best = { from: start, to: k - 1 };
        start = -1;
      }
    }
    return best;
  }
  let lastContact = -1;
  for (let k = 0; k < wet; k++) if (frames[k].touching.length > 0) lastContact = k;
  const from = lastContact + 1, to = wet - 1;
  return to - from >= 2 ? { from, to } : null;
}

export interface FlightAudit {
  window: FlightWindow;
  seconds: number;
  /** |L| at take-off, kg m^2/s. */
  momentum: number;
  /** Largest |L(t) - L(take-off)| / |L(take-off)| over the flight. */
  momentumDrift: number;
  /** Time of the largest drift, s. */
  momentumDriftAt: number;
  /** The centre of mass' downward acceleration over the flight (from its velocity), m/s^2. */
  fall: number;
  /** Change of the centre of mass' horizontal velocity over the flight, m/s. */
  horizontalDrift: number;
}

export function auditFlight(character: CharacterDef, frames: readonly TrajectoryFrame[], surfaceY: number | null): FlightAudit | null {
  const window = freeFlight(character, frames, surfaceY);
  if (!window) return null;
  const first = frames[window.from], last = frames[window.to];
  const m0 = momentumOf(character, first.bodies.flat());
  const ref = norm(m0.L);
  let drift = 0, driftAt = first.t;
  for (let k = window.from; k <= window.to; k++) {
    const m = momentumOf(character, frames[k].bodies.flat());
    const d = norm(sub(m.L, m0.L)) / ref;
    if (d > drift) {
      drift = d;
      driftAt = frames[k].t;
    }
  }
  const m1 = momentumOf(character, last.bodies.flat());
  const seconds = last.t - first.t;
  return {
    window,
    seconds,
    momentum: ref,
    momentumDrift: drift,
    momentumDriftAt: driftAt,
    fall: -(m1.vcom[1] - m0.vcom[1]) / seconds,
    horizontalDrift: Math.hypot(m1.vcom[0] - m0.vcom[0], m1.vcom[2] - m0.vcom[2]),
  };
}

/** The deepest overlap between non-adjacent segments over every frame of a run. */
export function deepestSelfOverlap(character: CharacterDef, frames: readonly TrajectoryFrame[]): Overlap & { t: number } {
  const meter = selfOverlapMeter(character);
  let deepest = { depth: 0, pair: null as [string, string] | null, t: 0 };
  for (const f of frames) {
    const o = meter(f.bodies.flat(), STRIDE);
    if (o.depth > deepest.depth) deepest = { ...o, t: f.t };
  }
  return deepest;
}

export interface ArmLine {
  t: number;
  /** Each arm's shoulder-to-hand line against the torso's long axis toward the head, degrees. */
  leftDeg: number;
  rightDeg: number;
  /** Distance between the two hands (the forearms' far ends), metres. */
  handGap: number;
}

/** Names of the bodies the arm line reads. */
export interface ArmBodies {
  torso: string;
  head: string;
  upperArms: [string, string];
  forearms: [string, string];
}

/**
 * The arm line at the first frame where the head reaches the water: an entry is made with the arms
 * locked overhead in line with the body and the hands together.
 */
export function armLineAtHeadEntry(character: CharacterDef, frames: readonly TrajectoryFrame[], surfaceY: number, names: ArmBodies): ArmLine | null {
  const head = character.bodyIndex(names.head);
  const k = frames.findIndex((f) => lowestY(character, f.bodies.flat(), head) <= surfaceY);
  if (k < 0) return null;
  const pose = frames[k].bodies.flat();
  const torso = character.bodyIndex(names.torso);
  const up = rotate(pose, torso * STRIDE + 3, [0, 1, 0]);
  const point = (body: number, local: V3): V3 => {
    const r = rotate(pose, body * STRIDE + 3, local);
    return [pose[body * STRIDE] + r[0], pose[body * STRIDE + 1] + r[1], pose[body * STRIDE + 2] + r[2]];
  };
  const arm = (side: 0 | 1) => {
    const upper = character.bodyIndex(names.upperArms[side]), fore = character.bodyIndex(names.forearms[side]);
    const shoulder = character.joints.find((j) => j.child === names.upperArms[side])!;
    const elbow = character.joints.find((j) => j.child === names.forearms[side])!;
    const ub = character.bodies[upper], fb = character.bodies[fore];
    const shoulderLocal = sub(shoulder.anchor, ub.com);
    // The hand: the forearm shape's end away from the elbow, along its long axis.
    const s = fb.shape;
    const reach = s.type === 'capsule' ? s.length / 2 + s.radius : s.type === 'sphere' ? s.radius : s.size[1] / 2;
    const elbowSide = Math.sign(elbow.anchor[1] - fb.com[1]) || 1;
    const hand = point(fore, [0, -elbowSide * reach, 0]);
    return { line: sub(hand, point(upper, shoulderLocal)), hand };
  };
  const l = arm(0), r = arm(1);
  const DEG = 180 / Math.PI;
  return { t: frames[k].t, leftDeg: angleBetween(l.line, up) * DEG, rightDeg: angleBetween(r.line, up) * DEG, handGap: norm(sub(l.hand, r.hand)) };
}
