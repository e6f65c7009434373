// Character files (public/models/characters/*.json): rigid segments and the joints between them,
// given in the zero pose: standing upright, feet on y = 0, facing +Z, the character's left along +X,
// arms hanging. Angles in files are degrees; everything else is SI. See docs/model-format.md.
import { Field, parseJson } from './check';

export type ShapeDef =
  | { type: 'capsule'; radius: number; length: number }
  | { type: 'box'; size: [number, number, number] }
  | { type: 'sphere'; radius: number };

export interface BodyDef {
  name: string;
  mass: number;
  /** Principal moments about the centre of mass, body frame (x lateral, y long axis, z forward). */
  inertia: [number, number, number];
  /** Centre of mass in the zero pose. */
  com: [number, number, number];
  shape: ShapeDef;
  collides: boolean;
  /** Water drag coefficients across and along the long axis. */
  drag: { normal: number; axial: number };
  /** What the body is made of, for the scene's contact materials (ski base, clothing...). */
  material?: string;
}

/** 'fixed' welds equipment (a ski) to a segment as they stand in the zero pose: no dofs, no servo. */
export type JointType = 'ball' | 'hinge' | 'universal' | 'fixed';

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
  maxOffset: number;
}

/** Contact between segments that no joint connects. */
export interface SelfCollisionDef {
  friction: number;
  softErp: number;
  softCfm: number;
}

/** A point fixed in a body: metres from its centre of mass, body frame. */
export interface BodyPoint {
  body: string;
  point: [number, number, number];
}

/** Two body points that a held grip joins once they are within reach (see the core's sim_add_grip). */
export interface GripDef {
  name: string;
  a: BodyPoint;
  b: BodyPoint;
  reach: number;
}

export interface CharacterDef {
  name: string;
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

const DOF_COUNT: Record<JointType, number> = { ball: 3, hinge: 1, universal: 2, fixed: 0 };
/** The core's limit on body materials (airtime_sim.h: SIM_MAX_MATERIALS). */
export const MAX_MATERIALS = 8;
const DEG = Math.PI / 180;

export function parseCharacter(file: string, text: string): CharacterDef {
  const root = parseJson(file, text);
  root.header('airtime-character', 1); // before the field check: a wrong kind of file should say so
  root.object(['format', 'version', 'name', 'description', 'bodies', 'joints', 'balance', 'selfCollision', 'grips']);
  const name = root.get('name').string();

  const bodies = root.get('bodies').array(1, 24).map(parseBody);
  const materials = new Set(bodies.flatMap((b) => (b.material ? [b.material] : [])));
  if (materials.size > MAX_MATERIALS) root.get('bodies').fail(`at most ${MAX_MATERIALS} materials, got ${materials.size}`);
  const bodyNames = new Map<string, number>();
  bodies.forEach((b, i) => {
    if (bodyNames.has(b.name)) root.get('bodies').array()[i].get('name').fail(`duplicate body name "${b.name}"`);
    bodyNames.set(b.name, i);
  });
  const bodyRef = (f: Field): string => {
    const n = f.string();
    if (!bodyNames.has(n)) f.fail(`no body named "${n}" (bodies: ${[...bodyNames.keys()].join(', ')})`);
    return n;
  };

  const jointFields = root.get('joints').array(0, 24);
  const joints = jointFields.map((f) => parseJoint(f, bodyRef));
  const children = new Set<string>();
  joints.forEach((j, i) => {
    if (children.has(j.child)) jointFields[i].get('child').fail(`body "${j.child}" already has a parent joint`);
    if (j.parent === j.child) jointFields[i].get('child').fail('a joint cannot join a body to itself');
    children.add(j.child);
  });
  const dofs = joints.flatMap((j) => j.dofs);
  const dofNames = new Map(dofs.map((d, i) => [d.id, i]));

  let balance: BalanceDef | undefined;
  const bf = root.opt('balance');
  if (bf) {
    bf.object(['ankles', 'heading', 'support', 'kp', 'kd', 'maxOffset']);
    const ankles = bf.get('ankles').array(2, 2).map((f) => {
      const id = f.string();
      if (!dofNames.has(id)) f.fail(`no dof named "${id}"`);
      return id;
    }) as [string, string];
    balance = {
      ankles,
      heading: bodyRef(bf.get('heading')),
      support: bf.get('support').array(2, 2).map(bodyRef) as [string, string],
      kp: bf.get('kp').number(),
      kd: bf.get('kd').number(),
      maxOffset: bf.get('maxOffset').number(0, 90) * DEG,
    };
  }

  const sf = root.opt('selfCollision')?.object(['friction', 'softErp', 'softCfm']);
  const selfCollision = sf && {
    friction: sf.get('friction').number(0, 10),
    softErp: sf.get('softErp').number(0, 1),
    softCfm: sf.get('softCfm').number(0, 1),
  };
  const pointRef = (f: Field): BodyPoint => {
    f.object(['body', 'point']);
    return { body: bodyRef(f.get('body')), point: f.get('point').vec(3) as [number, number, number] };
  };
  const gripFields = root.opt('grips')?.array(0, 8) ?? [];
  const grips = gripFields.map((f): GripDef => {
    f.object(['name', 'a', 'b', 'reach']);
    const grip = { name: f.get('name').string(40), a: pointRef(f.get('a')), b: pointRef(f.get('b')), reach: f.get('reach').number(0.001, 1) };
    if (grip.a.body === grip.b.body) f.get('b').get('body').fail('a grip joins two different bodies');
    return grip;
  });
  const gripNames = new Set<string>();
  grips.forEach((g, i) => {
    if (gripNames.has(g.name)) gripFields[i].get('name').fail(`duplicate grip name "${g.name}"`);
    gripNames.add(g.name);
  });

  return {
    name,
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

function parseBody(f: Field): BodyDef {
  f.object(['name', 'mass', 'inertia', 'com', 'shape', 'collides', 'drag', 'material']);
  const inertia = f.get('inertia').vec(3) as [number, number, number];
  inertia.forEach((v, i) => {
    if (!(v > 0)) f.get('inertia').fail(`moment ${i} must be positive, got ${v}`);
  });
  const [a, b, c] = inertia;
  if (a > b + c || b > a + c || c > a + b) f.get('inertia').fail('moments break the triangle inequality (no rigid body has them)');
  const sf = f.get('shape').object(['type', 'radius', 'length', 'size']);
  const type = sf.get('type').oneOf(['capsule', 'box', 'sphere'] as const);
  let shape: ShapeDef;
  if (type === 'capsule') shape = { type, radius: sf.get('radius').positive(), length: sf.get('length').number(0) };
  else if (type === 'box') {
    const size = sf.get('size').vec(3) as [number, number, number];
    if (size.some((s) => !(s > 0))) sf.get('size').fail('box sides must be positive');
    shape = { type, size };
  } else shape = { type, radius: sf.get('radius').positive() };
  const drag = f.opt('drag')?.object(['normal', 'axial']);
  return {
    name: f.get('name').string(),
    mass: f.get('mass').positive(),
    inertia,
    com: f.get('com').vec(3) as [number, number, number],
    shape,
    collides: f.opt('collides')?.boolean() ?? true,
    drag: { normal: drag?.get('normal').number(0, 5) ?? 1.1, axial: drag?.get('axial').number(0, 5) ?? 0.2 },
    material: f.opt('material')?.string(40),
  };
}

function parseJoint(f: Field, bodyRef: (f: Field) => string): JointDef {
  f.object(['name', 'type', 'parent', 'child', 'anchor', 'dofs', 'torqueLimit']);
  const name = f.get('name').string();
  const type = f.get('type').oneOf(['ball', 'hinge', 'universal', 'fixed'] as const);
  const n = DOF_COUNT[type];
  const dofFields = f.opt('dofs');
  if (type === 'fixed') {
    if (dofFields && dofFields.array().length > 0) dofFields.fail('a fixed joint has no dofs');
    if (f.has('torqueLimit')) f.get('torqueLimit').fail('a fixed joint has no servo, so no torque limit');
    return { name, type, parent: bodyRef(f.get('parent')), child: bodyRef(f.get('child')), anchor: f.get('anchor').vec(3) as [number, number, number], dofs: [], torqueLimit: 0 };
  }
  if (!dofFields) f.get('dofs'); // fails: "is missing"
  const list = dofFields!.array();
  if (list.length !== n) dofFields!.fail(`a ${type} joint has ${n} dof${n > 1 ? 's' : ''}, got ${list.length}`);
  const dofs = list.map((df): DofDef => {
    df.object(['name', 'axis', 'range', 'kp', 'kd']);
    const axis = df.get('axis').vec(3) as [number, number, number];
    const nonZero = axis.filter((v) => v !== 0);
    if (nonZero.length !== 1 || Math.abs(nonZero[0]) !== 1)
      df.get('axis').fail('must be a body axis: one of +-[1,0,0], +-[0,1,0], +-[0,0,1]');
    const [lo, hi] = df.get('range').range();
    const dofName = df.get('name').string();
    return {
      id: `${name}.${dofName}`,
      name: dofName,
      axis,
      range: [lo * DEG, hi * DEG],
      kp: df.get('kp').number(0),
      kd: df.get('kd').number(0),
    };
  });
  const used = new Set(dofs.map((d) => d.axis.findIndex((v) => v !== 0)));
  if (used.size !== dofs.length) dofFields!.fail('two dofs of one joint share a body axis');
  return {
    name,
    type,
    parent: bodyRef(f.get('parent')),
    child: bodyRef(f.get('child')),
    anchor: f.get('anchor').vec(3) as [number, number, number],
    dofs,
    torqueLimit: f.get('torqueLimit').positive(),
  };
}
