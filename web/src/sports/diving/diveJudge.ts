// The dive judge: reads a simulated dive (body poses over time) and says what it was, as a diving
// judge would: group, half somersaults, half twists, position, FINA number and letter, name, the
// 5 m degree of difficulty and the entry. It needs only poses and platform contact, so it judges a
// hand-made trajectory as readily as a simulated one.
//
// Rules (where FINA's words need numbers, these are the choices):
// - Take-off is the last sample touching the platform before the flight; the flight ends at the
//   first water touch (or the last sample).
// - Facing: the pelvis' forward axis at the start of the last stretch of platform contact (the
//   stance the take-off starts from), against the scene's outward direction. Not at the last
//   contact itself: a twisting take-off may already have turned the hips by then.
// - Somersaults: the torso's long axis, unwrapped in the vertical plane through the outward
//   direction, from take-off to entry; half somersaults = round(|rotation| / 180°). The rotation
//   is forward when it turns the way the diver faces.
// - Twists: the rotation about the torso's long axis, summed from pose to pose over the flight;
//   half twists = round(|twist| / 180°).
// - Position, from what is held in flight (take-off to entry), as FINA defines the positions:
//   tuck C when hips and knees are both bent past 90° for at least 0.15 s; pike B when the hips are
//   bent past 90° with the knees within 35° of straight for at least 0.15 s; straight A only when
//   the body is straight (trunk-to-thigh bend and knee bend each under 20°) for at least 75 % of
//   the flight. A twisting dive without a tuck or pike held 0.3 s is free, D. Any other dive did
//   not hold a position: its verdict says so and, like a failed dive, it has no DD.
// - Entry: head first when the head is below the feet at the water; the angle is the body axis'
//   (mid-feet to head) angle from vertical at first touch. An entry more than FLAT_ENTRY_DEG from
//   vertical (the body within 30° of level: a belly or back flop) is called flat, head or feet.
import { angleBetween, dot, rotate as rotateBy, twistBetween, type V3 } from '../../analysis/geometry';
import { degreeOfDifficulty5m, type Group, type Position } from './difficulty';

/** Beyond this angle from vertical an entry is flat (the body within 30° of level), degrees. */
export const FLAT_ENTRY_DEG = 60;

/** How the diver met the water: head first, feet first, or flat. */
export function entryKind(entry: { headFirst: boolean; angleDeg: number }): 'head first' | 'feet first' | 'flat' {
  return entry.angleDeg > FLAT_ENTRY_DEG ? 'flat' : entry.headFirst ? 'head first' : 'feet first';
}

export interface JudgeBodies {
  pelvis: number;
  torso: number;
  head: number;
  thighs: [number, number];
  shanks: [number, number];
  feet: [number, number];
}

/** One pose: body b's position at [b*stride .. +2] and quaternion (x,y,z,w) at [b*stride+3 .. +6]. */
export interface JudgeSample {
  t: number;
  onPlatform: boolean;
  inWater: boolean;
  bodies: ArrayLike<number>;
}

export interface JudgeInput {
  samples: JudgeSample[];
  stride: number;
  bodies: JudgeBodies;
  /** Horizontal unit vector from the platform toward the water. */
  outward: [number, number, number];
  entryCost?: number;
  /** The simulator's exact angle at first touch, when known (samples are coarser). */
  entryAngleDeg?: number;
}

export interface DiveVerdict {
  code: string;
  name: string;
  group: Group | 'twisting';
  baseGroup: Group;
  halfSomersaults: number;
  halfTwists: number;
  /** Null when no position was held (see the rules above). */
  position: Position | null;
  dd?: number;
  entry: { headFirst: boolean; angleDeg: number; cost?: number } | null;
  takeoffTime: number;
  /**
   * The position rule's evidence: the longest tuck and pike held in flight (seconds), and the time
   * the body was straight and that time's share of the flight.
   */
  held: { tuck: number; pike: number; straight: number; straightShare: number };
  /** Somersault rotation in degrees (signed: + forward) and twist in degrees. */
  rotationDeg: number;
  twistDeg: number;
  summary: string;
}

const DEG = 180 / Math.PI;

/** v turned by the orientation of the body whose sample starts at `at` (position 3, quaternion 4). */
const rotate = (b: ArrayLike<number>, at: number, v: V3): V3 => rotateBy(b, at + 3, v);
const pos = (b: ArrayLike<number>, at: number): V3 => [b[at], b[at + 1], b[at + 2]];

const HALF = '½';
function somersaultWords(half: number): string {
  if (half === 1) return 'dive';
  const whole = Math.floor(half / 2);
  const n = half % 2 ? (whole ? `${whole}${HALF}` : HALF) : `${whole}`;
  return `${n} somersault${half === 2 ? '' : 's'}`;
}
function twistWords(half: number): string {
  if (half === 0) return '';
  const whole = Math.floor(half / 2);
  const n = half % 2 ? (whole ? `${whole}${HALF}` : HALF) : `${whole}`;
  return `${n} twist${half === 2 ? '' : 's'}`;
}
const POSITION_WORDS: Record<Position, string> = { A: 'straight', B: 'pike', C: 'tuck', D: 'free' };
/** Thresholds of the position rules (degrees, seconds, share of the flight). */
export const POSITION_RULES = { bent: 90, pikeKnee: 35, hold: 0.15, freeHold: 0.3, straightBend: 20, straightShare: 0.75 } as const;
const GROUP_DIGIT: Record<Group, number> = { forward: 1, back: 2, reverse: 3, inward: 4 };

export function diveName(group: Group, halfSomersaults: number, halfTwists: number, position: Position | null): string {
  const words = [group, somersaultWords(halfSomersaults), twistWords(halfTwists)].filter(Boolean).join(' ');
  return position ? `${words} ${POSITION_WORDS[position]}` : `${words}, position not held`;
}

/** The FINA number and letter; without a letter when no position was held. */
export function diveCode(group: Group, halfSomersaults: number, halfTwists: number, position: Position | null): string {
  const number = halfTwists > 0 ? `5${GROUP_DIGIT[group]}${halfSomersaults}${halfTwists}` : `${GROUP_DIGIT[group]}0${halfSomersaults}`;
  return number + (position ?? '');
}

export function judgeDive(input: JudgeInput): DiveVerdict | null {
  const { samples, stride, bodies: B, outward } = input;
  const at = (b: number) => b * stride;
  const firstWater = samples.findIndex((s) => s.inWater);
  const end = firstWater < 0 ? samples.length - 1 : firstWater;
  // Take-off: the last platform contact before the flight.
  let takeoff = -1;
  for (let i = end; i >= 0; i--)
    if (samples[i].onPlatform) {
      takeoff = i;
      break;
    }
  if (takeoff < 0 || end - takeoff < 2) return null;
  const up: V3 = [0, 1, 0];

  // Facing in the stance the take-off starts from.
  let stance = takeoff;
  while (stance > 0 && samples[stance - 1].onPlatform) stance--;
  const forward0 = rotate(samples[stance].bodies, at(B.pelvis), [0, 0, 1]);
  const facing = dot(forward0, outward) >= 0 ? 1 : -1;
  const s0 = samples[takeoff].bodies;

  // Somersault: unwrapped angle of the torso's long axis in the plane (up, outward).
  const planeAngle = (b: ArrayLike<number>) => {
    const axis = rotate(b, at(B.torso), [0, 1, 0]);
    return Math.atan2(dot(axis, outward), dot(axis, up));
  };
  let rotation = 0;
  let prev = planeAngle(s0);
  let twist = 0;
  let prevAxis = rotate(s0, at(B.torso), [0, 1, 0]);
  let prevQ = [s0[at(B.torso) + 3], s0[at(B.torso) + 4], s0[at(B.torso) + 5], s0[at(B.torso) + 6]];
  let pikeHeld = 0, tuckHeld = 0, pikeRun = 0, tuckRun = 0, straightTime = 0;
  const R = POSITION_RULES;
  for (let i = takeoff + 1; i <= end; i++) {
    const b = samples[i].bodies;
    const a = planeAngle(b);
    let d = a - prev;
    if (d > Math.PI) d -= 2 * Math.PI;
    if (d < -Math.PI) d += 2 * Math.PI;
    rotation += d;
    prev = a;
    // Twist: the relative rotation between poses, projected on the long axis.
    const q = [b[at(B.torso) + 3], b[at(B.torso) + 4], b[at(B.torso) + 5], b[at(B.torso) + 6]];
    const axis = rotate(b, at(B.torso), [0, 1, 0]);
    twist += twistBetween(prevQ, q, prevAxis, axis);
    prevQ = q;
    prevAxis = axis;
    // Position: hip and knee bends.
    const dtSample = samples[i].t - samples[i - 1].t;
    let hip = 0, knee = 0, trunk = 0;
    const pelvisDown = rotate(b, at(B.pelvis), [0, -1, 0]);
    const torsoDown = rotate(b, at(B.torso), [0, -1, 0]);
    for (let side = 0; side < 2; side++) {
      const thigh = rotate(b, at(B.thighs[side]), [0, -1, 0]);
      const shank = rotate(b, at(B.shanks[side]), [0, -1, 0]);
      hip += angleBetween(pelvisDown, thigh) * DEG / 2;
      knee += angleBetween(thigh, shank) * DEG / 2;
      // Straight is judged from the trunk to the thighs: a bend at the waist is a bend too.
      trunk = Math.max(trunk, angleBetween(torsoDown, thigh) * DEG);
    }
    const tucked = hip > R.bent && knee > R.bent;
    const piked = hip > R.bent && knee < R.pikeKnee;
    if (trunk < R.straightBend && knee < R.straightBend) straightTime += dtSample;
    tuckRun = tucked ? tuckRun + dtSample : 0;
    pikeRun = piked ? pikeRun + dtSample : 0;
    tuckHeld = Math.max(tuckHeld, tuckRun);
    pikeHeld = Math.max(pikeHeld, pikeRun);
  }

  const halfSomersaults = Math.round(Math.abs(rotation) / Math.PI);
  const halfTwists = Math.round(Math.abs(twist) / Math.PI);
  const forwardRotation = rotation * facing >= 0;
  const baseGroup: Group = facing > 0 ? (forwardRotation ? 'forward' : 'reverse') : forwardRotation ? 'inward' : 'back';
  const flight = samples[end].t - samples[takeoff].t;
  const straightShare = flight > 0 ? straightTime / flight : 0;
  let position: Position | null = tuckHeld >= R.hold ? 'C' : pikeHeld >= R.hold ? 'B' : straightShare >= R.straightShare ? 'A' : null;
  if (halfTwists > 0 && tuckHeld < R.freeHold && pikeHeld < R.freeHold) position = 'D';

  let entry: DiveVerdict['entry'] = null;
  if (firstWater >= 0) {
    const b = samples[firstWater].bodies;
    const head = pos(b, at(B.head));
    const f0 = pos(b, at(B.feet[0])), f1 = pos(b, at(B.feet[1]));
    const feet: V3 = [(f0[0] + f1[0]) / 2, (f0[1] + f1[1]) / 2, (f0[2] + f1[2]) / 2];
    const axis: V3 = [head[0] - feet[0], head[1] - feet[1], head[2] - feet[2]];
    const headFirst = axis[1] < 0;
    const sampled = angleBetween(axis, headFirst ? [0, -1, 0] : [0, 1, 0]) * DEG;
    entry = { headFirst, angleDeg: headFirst && input.entryAngleDeg !== undefined ? input.entryAngleDeg : sampled, cost: input.entryCost };
  }
  const code = diveCode(baseGroup, halfSomersaults, halfTwists, position);
  const name = diveName(baseGroup, halfSomersaults, halfTwists, position);
  const dd = position ? degreeOfDifficulty5m(baseGroup, halfSomersaults, halfTwists, position) : undefined;
  const entryText = entry ? `, entry ${entryKind(entry)} ${entry.angleDeg.toFixed(0)}° from vertical` : ', no entry';
  return {
    code,
    name,
    group: halfTwists > 0 ? 'twisting' : baseGroup,
    baseGroup,
    halfSomersaults,
    halfTwists,
    position,
    dd,
    entry,
    takeoffTime: samples[takeoff].t,
    held: { tuck: tuckHeld, pike: pikeHeld, straight: straightTime, straightShare },
    rotationDeg: rotation * facing * DEG,
    twistDeg: twist * DEG,
    summary: `${code}, ${name}${dd !== undefined ? `, DD ${dd.toFixed(1)}` : ', no DD'}${entryText}`,
  };
}
