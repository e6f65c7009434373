// How deep the character's segments pass into each other: from the collision shapes of the
// character file and one pose, for every pair of segments that no joint connects. Computed here,
// not by ODE, so a test of the core's self-collision checks it against a second computation.
import type { BodyDef, CharacterDef } from '../model/character';
import { cross, dot, rotate, rotateInverse, segmentBoxSignedDistance, segmentDistance, sub, type V3 } from './geometry';

export interface Overlap {
  /** Penetration depth, metres (0 when no pair touches). */
  depth: number;
  pair: [string, string] | null;
}

interface Core {
  kind: 'segment' | 'box';
  /** Segment end points (a sphere's are equal) in the body frame, or the box's half sides. */
  a: V3;
  b: V3;
  half: V3;
  radius: number;
}

function coreOf(body: BodyDef): Core {
  const s = body.shape;
  if (s.type === 'capsule') return { kind: 'segment', a: [0, -s.length / 2, 0], b: [0, s.length / 2, 0], half: [0, 0, 0], radius: s.radius };
  if (s.type === 'sphere') return { kind: 'segment', a: [0, 0, 0], b: [0, 0, 0], half: [0, 0, 0], radius: s.radius };
  return { kind: 'box', a: [0, 0, 0], b: [0, 0, 0], half: [s.size[0] / 2, s.size[1] / 2, s.size[2] / 2], radius: 0 };
}

/** The pairs of body indices that no joint connects. */
export function nonAdjacentPairs(character: CharacterDef): [number, number][] {
  const joined = new Set(character.joints.map((j) => key(character.bodyIndex(j.parent), character.bodyIndex(j.child))));
  const pairs: [number, number][] = [];
  for (let i = 0; i < character.bodies.length; i++)
    for (let j = i + 1; j < character.bodies.length; j++) if (!joined.has(key(i, j))) pairs.push([i, j]);
  return pairs;
}

const key = (i: number, j: number) => (i < j ? `${i}:${j}` : `${j}:${i}`);

/** Separating-axis overlap of two boxes: the least depth over the 15 axes, 0 when separated. */
function boxBoxDepth(ca: V3, qa: ArrayLike<number>, qaAt: number, ha: V3, cb: V3, qb: ArrayLike<number>, qbAt: number, hb: V3): number {
  const A: V3[] = [rotate(qa, qaAt, [1, 0, 0]), rotate(qa, qaAt, [0, 1, 0]), rotate(qa, qaAt, [0, 0, 1])];
  const B: V3[] = [rotate(qb, qbAt, [1, 0, 0]), rotate(qb, qbAt, [0, 1, 0]), rotate(qb, qbAt, [0, 0, 1])];
  const d = sub(cb, ca);
  const axes: V3[] = [...A, ...B];
  for (const u of A) for (const v of B) {
    const c = cross(u, v);
    const n = Math.hypot(...c);
    if (n > 1e-9) axes.push([c[0] / n, c[1] / n, c[2] / n]);
  }
  let least = Infinity;
  for (const n of axes) {
    const ra = ha[0] * Math.abs(dot(A[0], n)) + ha[1] * Math.abs(dot(A[1], n)) + ha[2] * Math.abs(dot(A[2], n));
    const rb = hb[0] * Math.abs(dot(B[0], n)) + hb[1] * Math.abs(dot(B[1], n)) + hb[2] * Math.abs(dot(B[2], n));
    const depth = ra + rb - Math.abs(dot(d, n));
    if (depth <= 0) return 0;
    least = Math.min(least, depth);
  }
  return least;
}

/**
 * A function giving the deepest overlap between non-adjacent segments in one pose: body i's centre
 * at pose[i*stride .. +2], its orientation (x, y, z, w) at pose[i*stride+3 .. +6].
 */
export function selfOverlapMeter(character: CharacterDef): (pose: ArrayLike<number>, stride: number) => Overlap {
  const cores = character.bodies.map(coreOf);
  const pairs = nonAdjacentPairs(character);
  return (pose, stride) => {
    const centre = (i: number): V3 => [pose[i * stride], pose[i * stride + 1], pose[i * stride + 2]];
    const toWorld = (i: number, p: V3): V3 => {
      const r = rotate(pose, i * stride + 3, p);
      const c = centre(i);
      return [c[0] + r[0], c[1] + r[1], c[2] + r[2]];
    };
    let deepest: Overlap = { depth: 0, pair: null };
    for (const [i, j] of pairs) {
      const ci = cores[i], cj = cores[j];
      let depth: number;
      if (ci.kind === 'box' && cj.kind === 'box') {
        depth = boxBoxDepth(centre(i), pose, i * stride + 3, ci.half, centre(j), pose, j * stride + 3, cj.half);
      } else if (ci.kind === 'box' || cj.kind === 'box') {
        const [bi, si] = ci.kind === 'box' ? [i, j] : [j, i];
        const box = cores[bi], seg = cores[si];
        const local = (p: V3) => rotateInverse(pose, bi * stride + 3, sub(toWorld(si, p), centre(bi)));
        depth = seg.radius - segmentBoxSignedDistance(local(seg.a), local(seg.b), box.half);
      } else {
        depth = ci.radius + cj.radius - segmentDistance(toWorld(i, ci.a), toWorld(i, ci.b), toWorld(j, cj.a), toWorld(j, cj.b));
      }
      if (depth > deepest.depth) deepest = { depth, pair: [character.bodies[i].name, character.bodies[j].name] };
    }
    return deepest;
  };
}
