// Character files (public/models/characters/*.json): rigid segments and the joints between them,
// given in the zero pose: standing upright, feet on y = 0, facing +Z, the character's left along +X,
// arms hanging. Angles in files are degrees; everything else is SI. See docs/model-format.md.
import type { Static } from '@sinclair/typebox';
import { fieldPath, ModelError, readDocument } from './check';
import { detCos, detSin } from './detmath';
import { CHARACTER_FORMAT, CharacterFile, type BodyFile, type Grip, type JointFile, type SelfCollision, type Shape, type BodyPoint as BodyPointSchema } from './schema/character';

export type ShapeDef = Static<typeof Shape>;

/** A body as the file gives it, with `collides` (default true) and `drag` (default 1.1, 0.2) filled
 *  in, and its zero-pose orientation as a quaternion (x, y, z, w; the identity without a rotation). */
export type BodyDef = BodyFile & Required<Pick<BodyFile, 'collides' | 'drag'>> & { quaternion: [number, number, number, number] };

export type JointType = JointFile['type'];

export interface DofDef {
  /** "joint.dof", e.g. "hip_l.flex": the name poses use. */
  id: string;
  name: string;
  axis: [number, number, number];
  /** Radians. */
  range: [number, number];
  kp: number;
  kd: number;
}

export interface JointDef {
  name: string;
  type: JointType;
  parent: string;
  child: string;
  anchor: [number, number, number];
  dofs: DofDef[];
  torqueLimit: number;
}

export interface BalanceDef {
  ankles: [string, string];
  heading: string;
  support: [string, string];
  kp: number;
  kd: number;
  /** Radians (the file's degrees). */
  maxOffset: number;
  /** Where "forward" lies: flattened onto the ground, or in the heading body's own plane. */
  plane: 'ground' | 'heading';
}

/** Contact between segments that no joint connects. */
export type SelfCollisionDef = Static<typeof SelfCollision>;

/** A point fixed in a body: metres from its centre of mass, body frame. */
export type BodyPoint = Static<typeof BodyPointSchema>;

/** Two body points that a held grip joins once they are within reach (see the core's sim_add_grip). */
export type GripDef = Static<typeof Grip>;

export interface CharacterDef {
  name: string;
  /** A board rider's stance (the file's `stance`); undefined for a character on no board. */
  stance?: 'regular' | 'goofy';
  bodies: BodyDef[];
  joints: JointDef[];
  /** All dofs in ABI order (joint order, then dof order within a joint). */
  dofs: DofDef[];
  balance?: BalanceDef;
  selfCollision?: SelfCollisionDef;
  grips: GripDef[];
  bodyIndex(name: string): number;
  dofIndex(id: string): number;
}

/** The core's limit on body materials (airtime_sim.h: SIM_MAX_MATERIALS). */
export const MAX_MATERIALS = 8;
const DEG = Math.PI / 180;


export function parseCharacter(file: string, text: string): CharacterDef {
  const doc = readDocument(file, text, CharacterFile, CHARACTER_FORMAT, 1);
  const fail = (problem: string, ...path: (string | number)[]): never => {
    throw new ModelError(file, fieldPath(...path), problem);
  };

  // Rules of one body or joint first, then names and references across the file.
  doc.bodies.forEach((b, i) => {
    const [a, bb, c] = b.inertia;
    if (a > bb + c || bb > a + c || c > a + bb) fail('moments break the triangle inequality (no rigid body has them)', 'bodies', i, 'inertia');
    if (b.rotation && Math.abs(Math.hypot(...b.rotation.axis) - 1) > 1e-6) fail('must be a unit vector', 'bodies', i, 'rotation', 'axis');
  });
  doc.joints.forEach((j, i) => {
    (j.dofs ?? []).forEach((d, k) => {
      const nonZero = d.axis.filter((v) => v !== 0);
      if (nonZero.length !== 1 || Math.abs(nonZero[0]) !== 1)
        fail('must be a body axis: one of +-[1,0,0], +-[0,1,0], +-[0,0,1]', 'joints', i, 'dofs', k, 'axis');
      const [lo, hi] = d.range;
      if (lo > hi) fail(`lo (${lo}) is above hi (${hi})`, 'joints', i, 'dofs', k, 'range');
    });
    const used = new Set((j.dofs ?? []).map((d) => d.axis.findIndex((v) => v !== 0)));
    if (used.size !== (j.dofs ?? []).length) fail('two dofs of one joint share a body axis', 'joints', i, 'dofs');
  });

  const bodies = doc.bodies.map(bodyDef);
  const materials = new Set(bodies.flatMap((b) => (b.material ? [b.material] : [])));
  if (materials.size > MAX_MATERIALS) fail(`at most ${MAX_MATERIALS} materials, got ${materials.size}`, 'bodies');
  const bodyNames = new Map<string, number>();
  bodies.forEach((b, i) => {
    if (bodyNames.has(b.name)) fail(`duplicate body name "${b.name}"`, 'bodies', i, 'name');
    bodyNames.set(b.name, i);
  });
  const bodyRef = (n: string, ...path: (string | number)[]): string => {
    if (!bodyNames.has(n)) fail(`no body named "${n}" (bodies: ${[...bodyNames.keys()].join(', ')})`, ...path);
    return n;
  };

  const joints = doc.joints.map((j, i): JointDef => ({
    name: j.name,
    type: j.type,
    parent: bodyRef(j.parent, 'joints', i, 'parent'),
    child: bodyRef(j.child, 'joints', i, 'child'),
    anchor: j.anchor,
    dofs: (j.dofs ?? []).map((d): DofDef => ({
      id: `${j.name}.${d.name}`,
      name: d.name,
      axis: d.axis,
      range: [d.range[0] * DEG, d.range[1] * DEG],
      kp: d.kp,
      kd: d.kd,
    })),
    torqueLimit: j.type === 'fixed' ? 0 : j.torqueLimit,
  }));
  // A tree, but for welds that close a loop: a board under both feet has two bindings. A dof is
  // measured against one parent, so only a fixed joint may give a body its second.
  const children = new Map<string, JointType>();
  joints.forEach((j, i) => {
    const first = children.get(j.child);
    if (first && (first !== 'fixed' || j.type !== 'fixed'))
      fail(`body "${j.child}" already has a parent joint (only fixed joints may share a child, to close a loop)`, 'joints', i, 'child');
    if (j.parent === j.child) fail('a joint cannot join a body to itself', 'joints', i, 'child');
    children.set(j.child, j.type);
  });
  const dofs = joints.flatMap((j) => j.dofs);
  const dofNames = new Map(dofs.map((d, i) => [d.id, i]));

  const bf = doc.balance;
  let balance: BalanceDef | undefined;
  if (bf) {
    bf.ankles.forEach((id, k) => {
      if (!dofNames.has(id)) fail(`no dof named "${id}"`, 'balance', 'ankles', k);
    });
    balance = {
      ankles: [bf.ankles[0], bf.ankles[1]],
      heading: bodyRef(bf.heading, 'balance', 'heading'),
      support: [bodyRef(bf.support[0], 'balance', 'support', 0), bodyRef(bf.support[1], 'balance', 'support', 1)],
      kp: bf.kp,
      kd: bf.kd,
      maxOffset: bf.maxOffset * DEG,
      plane: bf.plane ?? 'ground',
    };
  }

  const sf = doc.selfCollision;
  const selfCollision = sf && { friction: sf.friction, softErp: sf.softErp, softCfm: sf.softCfm };
  const grips = (doc.grips ?? []).map((g, i): GripDef => {
    const point = (p: BodyPoint, key: 'a' | 'b'): BodyPoint => ({ body: bodyRef(p.body, 'grips', i, key, 'body'), point: p.point });
    const grip = { name: g.name, a: point(g.a, 'a'), b: point(g.b, 'b'), reach: g.reach };
    if (grip.a.body === grip.b.body) fail('a grip joins two different bodies', 'grips', i, 'b', 'body');
    return grip;
  });
  const gripNames = new Set<string>();
  grips.forEach((g, i) => {
    if (gripNames.has(g.name)) fail(`duplicate grip name "${g.name}"`, 'grips', i, 'name');
    gripNames.add(g.name);
  });

  return {
    name: doc.name,
    stance: doc.stance,
    bodies,
    joints,
    dofs,
    balance,
    selfCollision,
    grips,
    bodyIndex(n) {
      const i = bodyNames.get(n);
      if (i === undefined) throw new Error(`${file}: no body named "${n}"`);
      return i;
    },
    dofIndex(id) {
      const i = dofNames.get(id);
      if (i === undefined) throw new Error(`${file}: no dof named "${id}"`);
      return i;
    },
  };
}

function bodyDef(b: BodyFile): BodyDef {
  const s = b.shape;
  const shape: ShapeDef =
    s.type === 'capsule' ? { type: s.type, radius: s.radius, length: s.length } : s.type === 'box' ? { type: s.type, size: s.size } : { type: s.type, radius: s.radius };
  return {
    name: b.name,
    mass: b.mass,
    inertia: b.inertia,
    com: b.com,
    shape,
    collides: b.collides ?? true,
    drag: { normal: b.drag?.normal ?? 1.1, axial: b.drag?.axial ?? 0.2 },
    material: b.material,
    sidecut: b.sidecut,
    look: b.look,
    quaternion: b.rotation ? axisAngleQuaternion(b.rotation.axis, b.rotation.degrees * DEG) : [0, 0, 0, 1],
  };
}

/** (x, y, z, w) for a turn about a unit axis; detmath's trigonometry, so Node and the browser agree. */
function axisAngleQuaternion(axis: [number, number, number], angle: number): [number, number, number, number] {
  const s = detSin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, detCos(angle / 2)];
}
