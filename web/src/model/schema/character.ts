// The character file format (public/models/characters/*.json): rigid segments and the joints
// between them in the zero pose, equipment (a ski) welded on with fixed joints, the balance
// controller, self-collision and grips. Angles are degrees, everything else SI.
import { Type, type Static } from '@sinclair/typebox';
import { Color, Description, header, NamePair, Positive, Range, Strict, Text, Vector2, Vector3 } from './common';

export const CHARACTER_FORMAT = 'airtime-character';

export const Shape = Type.Union([
  Strict({
    type: Type.Literal('capsule'),
    radius: Positive('m'),
    length: Type.Number({ minimum: 0, description: 'm, the straight part between the two caps, along the body\'s Y axis.' }),
  }),
  Strict({ type: Type.Literal('box'), size: Vector3({ description: 'Full side lengths (m) along X, Y, Z.' }, Positive()) }),
  Strict({ type: Type.Literal('sphere'), radius: Positive('m') }),
], { description: 'The collision shape, centred on the centre of mass.' });

export const Look = Strict({
  part: Type.Optional(Type.Union(['trunk', 'hips', 'head', 'limb', 'hand', 'foot', 'equipment'].map((p) => Type.Literal(p))
    , { description: 'The drawn form over the shape: "trunk" broad at the shoulders, "hips" rounded, "head" with a neck down to its joint and a nose to its front (+Z), "limb" tapering from its parent joint to the next, "hand" a limb with a hand at its far end, "foot" heel to toe with a flat sole, "equipment" drawn rigid, as its shape (default: "limb").' })),
  color: Color('What covers it: skin, a suit, a sleeve.'),
  panel: Type.Optional(Strict({
    color: Color('The panel\'s colour.'),
    toward: Vector3({ description: 'A unit direction in the body frame (x lateral, y along, z forward).' }),
    from: Range(-1, 1, 'The panel covers the surface whose outward direction has a cosine above this with `toward`.'),
  }, { description: 'A patch in a second colour: hair on the back of a head, a stripe down one side of a suit, so that left and right differ and a twist reads.' })),
}, { description: 'How the body is drawn. Nothing here changes the physics.' });

export const Body = Strict({
  name: Text(200, { description: 'Unique among the bodies; joints, grips and scenes refer to it.' }),
  mass: Positive('kg'),
  inertia: Vector3({ description: 'Principal moments about the centre of mass (kg m²), body frame: x lateral, y along the segment, z forward. Each positive; together they satisfy the triangle inequality.' }, Positive()),
  com: Vector3({ description: 'Centre of mass in the zero pose (m).' }),
  shape: Shape,
  collides: Type.Optional(Type.Boolean({ description: 'Whether it touches the surroundings (default true).' })),
  drag: Type.Optional(Strict({
    normal: Range(0, 5, 'Drag coefficient across the long axis (default 1.1).'),
    axial: Range(0, 5, 'Drag coefficient along the long axis (default 0.2).'),
  }, { description: 'Water and air drag coefficients.' })),
  material: Type.Optional(Text(40, { description: 'What it is made of, for the scene\'s contact materials ("ski base", "clothing"); at most 8 per character.' })),
  sidecut: Type.Optional(Positive('m: the radius of a board\'s or ski\'s edge arc; on edge, with a contact material\'s edge model, it carves a turn of radius sidecut × cos(edge angle).')),
  look: Type.Optional(Look),
  rotation: Type.Optional(Strict({
    axis: Vector3({ description: 'A unit axis (zero-pose frame).' }),
    degrees: Range(-180, 180, 'The angle about it, by the right-hand rule.'),
  }, { description: 'The body\'s orientation in the zero pose (default none: aligned with the world). A splayed leg, a foot turned on a binding. Its dof axes and shape are in its own, rotated frame.' })),
});

export const Dof = Strict({
  name: Text(200, { description: 'Poses name the dof "joint.dof", e.g. "hip_l.flex".' }),
  axis: Vector3({ description: 'A signed body axis of the child (in its own frame, which is the world\'s in the zero pose unless the child has a rotation): one of ±[1,0,0], ±[0,1,0], ±[0,0,1]; positive angles turn by the right-hand rule from the zero pose. No two dofs of a joint share an axis.' }),
  range: Vector2({ description: '[lo, hi] in degrees, lo <= hi.' }),
  kp: Type.Number({ minimum: 0, description: 'N·m/rad, on that body axis of the child.' }),
  kd: Type.Number({ minimum: 0, description: 'N·m·s/rad.' }),
});

const jointCommon = {
  name: Text(200),
  parent: Text(200, { description: 'A body.' }),
  child: Text(200, { description: 'A body; each body is the child of at most one joint, but for fixed joints, which may share a child to close a loop.' }),
  anchor: Vector3({ description: 'The joint\'s centre in the zero pose (m).' }),
};
const servoJoint = <T extends 'ball' | 'universal' | 'hinge'>(type: T, n: number, what: string) =>
  Strict({
    ...jointCommon,
    type: Type.Literal(type, { description: what }),
    dofs: Type.Array(Dof, { minItems: n, maxItems: n, description: `${n} dof${n > 1 ? 's' : ''}, first nearest the parent.`, errorMessage: `a ${type} joint has ${n} dof${n > 1 ? 's' : ''}` }),
    torqueLimit: Positive('N·m, per dof.'),
  });

export const Joint = Type.Union([
  servoJoint('ball', 3, 'Three rotations composed in dof order.'),
  servoJoint('hinge', 1, 'One rotation.'),
  servoJoint('universal', 2, 'Two rotations.'),
  Strict({
    ...jointCommon,
    type: Type.Literal('fixed', { description: 'Welds equipment (a ski) to its segment as they stand in the zero pose: no dofs, no servo.' }),
    dofs: Type.Optional(Type.Array(Dof, { maxItems: 0, errorMessage: 'a fixed joint has no dofs' })),
    torqueLimit: Type.Optional(Type.Never({ errorMessage: 'a fixed joint has no servo, so no torque limit' })),
  }),
]);

export const Balance = Strict({
  ankles: NamePair({ description: 'Two ankle pitch dofs ("ankle_l.flex").' }),
  heading: Text(200, { description: 'The body whose heading sets "forward".' }),
  support: NamePair({ description: 'Two bodies whose midpoint is the support centre.' }),
  kp: Type.Number({ description: 'rad per m of centre-of-mass error.' }),
  kd: Type.Number({ description: 'rad per m/s.' }),
  maxOffset: Range(0, 90, 'deg, the largest ankle correction.'),
  plane: Type.Optional(Type.Union([Type.Literal('ground'), Type.Literal('heading')], { description: '"ground" (default): forward is the heading body\'s +Z flattened onto the ground. "heading": as it stands, so the centre of mass is held over the heading body (a board) in its own plane, as the paper\'s rider on a board does, on a wall too.' })),
}, { description: 'The balance controller of stand and crouch actions.' });

export const SelfCollision = Strict({
  friction: Range(0, 10),
  softErp: Range(0, 1),
  softCfm: Range(0, 1),
}, { description: 'With it, segments that no joint connects collide with each other.' });

export const BodyPoint = Strict({
  body: Text(200),
  point: Vector3({ description: 'm from the body\'s centre of mass, body frame.' }),
});

export const Grip = Strict({
  name: Text(40, { description: 'Unique among the grips; palette actions hold or let go of it by name.' }),
  a: BodyPoint,
  b: BodyPoint,
  reach: Range(0.001, 1, 'm: a held grip engages once a and b are this close.'),
}, { description: 'Two points on two different bodies that a ball joint joins while an action holds the grip.' });

export const CharacterFile = Strict({
  ...header(CHARACTER_FORMAT, 1),
  name: Text(200),
  description: Description,
  stance: Type.Optional(Type.Union([Type.Literal('regular'), Type.Literal('goofy')], { description: 'A rider on a board: regular leads with the left foot (the board\'s nose toward the character\'s left, +X), goofy with the right. Judges read it for frontside and backside, and which hand is the front one.' })),
  bodies: Type.Array(Body, { minItems: 1, maxItems: 24 }),
  joints: Type.Array(Joint, { maxItems: 24 }),
  balance: Type.Optional(Balance),
  selfCollision: Type.Optional(SelfCollision),
  grips: Type.Optional(Type.Array(Grip, { maxItems: 8 })),
}, {
  title: 'Airtime character',
  description: 'Rigid segments and the joints between them, given in the zero pose: upright, feet on y = 0, facing +Z, the character\'s left along +X, arms hanging (web/src/model/character.ts, parseCharacter). Rules JSON Schema cannot state, which parseCharacter also enforces: body names are unique and every reference names a body (or, for balance.ankles, a dof); a body is the child of at most one joint (fixed joints may share a child, closing a loop: a board under two feet) and never its own parent; a dof range\'s lo <= hi; a dof axis is a signed body axis and no two dofs of a joint share one; the moments of inertia satisfy the triangle inequality; at most 8 materials; grip names are unique and a grip joins two different bodies.',
});

export type CharacterFile = Static<typeof CharacterFile>;
export type BodyFile = Static<typeof Body>;
export type LookFile = Static<typeof Look>;
export type JointFile = Static<typeof Joint>;
export type DofFile = Static<typeof Dof>;
