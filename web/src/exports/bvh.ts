// A take's motion as BVH (Biovision hierarchy), which Blender, MotionBuilder and most retargeting
// tools read: the character's joint tree with offsets from the zero pose, the root's position and
// every body's rotation relative to its parent's, per trajectory frame. Units: centimetres and
// degrees. The rest pose is the zero pose (upright, facing +Z, left along +X, Y up), so a joint's
// local rotation is its parent's turn from the zero pose undone, then its own.
import type { CharacterDef } from '../model/character';
import type { TrajectoryDoc } from './trajectory';

type Quat = [number, number, number, number]; // x y z w

const CM = 100;

interface Node {
  body: number;
  name: string;
  /** Zero-pose position of its joint (the root: its centre of mass), m. */
  at: [number, number, number];
  children: Node[];
}

/** The joint tree: the body that is nobody's child is the root; each other body hangs from the first joint naming it. */
function tree(character: CharacterDef): Node {
  const bodies = character.bodies;
  const childOf = new Map<string, { parent: string; anchor: [number, number, number] }>();
  for (const j of character.joints) if (!childOf.has(j.child)) childOf.set(j.child, { parent: j.parent, anchor: j.anchor });
  const roots = bodies.filter((b) => !childOf.has(b.name));
  if (roots.length !== 1) throw new Error(`a BVH needs one root body; ${character.name} has ${roots.map((b) => b.name).join(', ') || 'none'}`);
  const nodes = new Map(bodies.map((b, i) => [b.name, { body: i, name: b.name, at: childOf.get(b.name)?.anchor ?? b.com, children: [] as Node[] }]));
  for (const [child, { parent }] of childOf) nodes.get(parent)!.children.push(nodes.get(child)!);
  return nodes.get(roots[0].name)!;
}

function mul(a: Quat, b: Quat): Quat {
  const [ax, ay, az, aw] = a, [bx, by, bz, bw] = b;
  return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz];
}
const conj = (q: Quat): Quat => [-q[0], -q[1], -q[2], q[3]];

/** Z, X, Y Euler angles (degrees) of a unit quaternion, applied in that order (R = Rz Rx Ry): BVH's usual channel order. */
function zxy(q: Quat): [number, number, number] {
  const [x, y, z, w] = q;
  // Rotation matrix entries used by the ZXY decomposition.
  const m21 = 2 * (y * z + w * x);
  const m20 = 2 * (x * z - w * y), m22 = 1 - 2 * (x * x + y * y);
  const m01 = 2 * (x * y - w * z), m11 = 1 - 2 * (x * x + z * z);
  const rx = Math.asin(Math.max(-1, Math.min(1, m21)));
  let rz: number, ry: number;
  if (Math.abs(m21) < 0.999999) {
    rz = Math.atan2(-m01, m11);
    ry = Math.atan2(-m20, m22);
  } else {
    rz = Math.atan2(2 * (x * y + w * z), 1 - 2 * (y * y + z * z));
    ry = 0;
  }
  const d = 180 / Math.PI;
  return [rz * d, rx * d, ry * d];
}

const fmt = (v: number) => (Math.abs(v) < 5e-7 ? '0' : v.toFixed(6).replace(/\.?0+$/, ''));

export function bvh(character: CharacterDef, doc: TrajectoryDoc): string {
  const root = tree(character);
  const zero = character.bodies.map((b) => b.quaternion as Quat);
  const order: Node[] = [];
  const lines: string[] = ['HIERARCHY'];
  const write = (n: Node, parent: Node | null, depth: number) => {
    const pad = '  '.repeat(depth);
    order.push(n);
    const off = parent ? n.at.map((v, k) => (v - parent.at[k]) * CM) : [0, 0, 0];
    lines.push(`${pad}${parent ? 'JOINT' : 'ROOT'} ${n.name}`, `${pad}{`, `${pad}  OFFSET ${off.map(fmt).join(' ')}`);
    lines.push(`${pad}  CHANNELS ${parent ? 3 : 6}${parent ? '' : ' Xposition Yposition Zposition'} Zrotation Xrotation Yrotation`);
    for (const c of n.children) write(c, n, depth + 1);
    if (n.children.length === 0) {
      // The segment's far end: from its joint through its centre of mass, as far again.
      const b = character.bodies[n.body];
      const end = b.com.map((v, k) => (v - n.at[k]) * 2 * CM);
      lines.push(`${pad}  End Site`, `${pad}  {`, `${pad}    OFFSET ${end.map(fmt).join(' ')}`, `${pad}  }`);
    }
    lines.push(`${pad}}`);
  };
  write(root, null, 0);
  const parentOf = new Map<number, number>();
  const link = (n: Node) => n.children.forEach((c) => { parentOf.set(c.body, n.body); link(c); });
  link(root);
  lines.push('MOTION', `Frames: ${doc.frames.length}`, `Frame Time: ${fmt(doc.dt)}`);
  for (const f of doc.frames) {
    // Each body's turn from the zero pose, world frame.
    const turn = f.bodies.map((s, i) => mul([s[3], s[4], s[5], s[6]], conj(zero[i])));
    const values: number[] = [];
    for (const n of order) {
      const s = f.bodies[n.body];
      if (n === root) {
        // The root's joint is its centre of mass: its position, less the zero pose's (the OFFSET is 0).
        values.push(s[0] * CM, s[1] * CM, s[2] * CM);
      }
      const p = parentOf.get(n.body);
      const local = p === undefined ? turn[n.body] : mul(conj(turn[p]), turn[n.body]);
      values.push(...zxy(local));
    }
    lines.push(values.map(fmt).join(' '));
  }
  return lines.join('\n') + '\n';
}
