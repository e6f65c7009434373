// The scene file format (public/models/scenes/*.json): the physics settings, where the character
// starts, the terrain it touches (statics: boxes, planes, height fields, swept profiles, triangle
// meshes, sections swept along a path), contact materials between its body materials and the
// terrain's surfaces, the media (water, air), the sensors and helpers inside the step (touchdown,
// stabilizer, run end), and what only the eye sees (scenery, camera).
import { Type, type Static } from '@sinclair/typebox';
import { Color, Description, header, NamePair, Positive, Range, Strict, Text, Vector2, Vector3, vector, type Vec3 } from './common';

export const SCENE_FORMAT = 'airtime-scene';
/** The core's limits (airtime_sim.h): SIM_BUILD_DOUBLES, and the mesh sizes it takes. */
export const MAX_HEIGHT_SAMPLES = 65536;
export const MAX_MESH_VERTICES = 4096;
export const MAX_MESH_TRIANGLES = 8192;

export const Physics = Strict({
  dt: Range(1e-5, 0.01, 'Time step (s).'),
  gravity: Range(-100, 0, 'm/s², along Y.'),
  contactErp: Range(0, 1),
  contactCfm: Range(0, 1),
  jointErp: Range(0.01, 1, 'The share of a joint\'s separation corrected per step.'),
  maxSpeed: Range(1, 1000, 'm/s: a body faster than this flags the run as blown up.'),
  solverIterations: Type.Integer({ minimum: 0, maximum: 500, description: '0: ODE\'s direct dWorldStep; n > 0: dWorldQuickStep with n iterations.' }),
});

export const Placement = Strict({
  position: Vector3({ description: 'Where the feet\'s zero-pose origin goes (m).' }),
  yaw: Range(-360, 360, 'deg about +Y; 0 faces +Z.'),
  pitch: Type.Optional(Range(-80, 80, 'deg about the character\'s left: + leans forward, square to a slope (default 0).')),
  run: Type.Optional(Vector3({ description: 'Unit direction a start action\'s offset moves the placement along (down an in-run).' })),
});

// --- Terrain: what the character touches ------------------------------------------------------

const staticCommon = {
  name: Text(200, { description: 'Shown in messages and the view.' }),
  friction: Range(0, 10, 'Coefficient of the normal force, where no contact material applies.'),
  surface: Type.Optional(Text(40, { description: 'The surface contact materials name ("snow"); at most 16 per scene.' })),
  color: Type.Optional(Color('Drawn colour (default "#9aa4ad").')),
};
const thickness = Type.Optional(Range(0.01, 1000, 'm of solid under the lowest sample (default 1).'));

export const BoxStatic = Strict({
  shape: Type.Literal('box'),
  ...staticCommon,
  size: Vector3({ description: 'Full sides (m).' }, Positive()),
  center: Vector3(),
});

export const PlaneStatic = Strict({
  shape: Type.Literal('plane'),
  ...staticCommon,
  normal: Vector3({ description: 'Unit normal; the solid is on the other side.' }),
  offset: Type.Number({ description: 'm from the origin along the normal.' }),
});

export const HeightfieldStatic = Strict({
  shape: Type.Literal('heightfield'),
  ...staticCommon,
  size: Vector2({ description: '[width along X, depth along Z] (m).' }, Positive()),
  heights: Type.Array(Type.Array(Type.Number(), { minItems: 2 }), {
    minItems: 2,
    description: 'Rows of samples above center, all of one length: row r at z = -depth/2 + r·depth/(rows-1), each from x = -width/2 to +width/2. At most 65536 samples.',
  }),
  center: Vector3(),
  thickness,
});

export const ProfileSegment = Type.Union([
  Strict({ length: Positive('m along the ground.'), slope: Range(-89, 89, 'deg, + up as z grows.') }),
  Strict({ radius: Positive('m.'), to: Range(-89, 89, 'The slope (deg) at the arc\'s end; it starts at the slope before it.') }),
], { description: 'A straight run or a circular arc (drawn in 1 degree steps).' });

export const ProfileStatic = Strict({
  shape: Type.Literal('profile'),
  ...staticCommon,
  size: Vector2({ description: '[width across X, sample spacing along Z] (m): the width positive, the spacing at least 0.01.' }),
  profile: Type.Union([
    Type.Array(Vector2({ description: '[z, y]' }), { minItems: 2, description: 'Points [z, y] with z increasing, linear between them.' }),
    Strict({
      start: Vector2({ description: '[z, y] where the profile starts.' }),
      segments: Type.Array(ProfileSegment, { minItems: 1 }),
    }, { description: 'Drawn as a rider meets it: straights and arcs from a start point.' }),
  ], { description: 'The ground\'s height along the run, z counted from center; swept across the width.' }),
  center: Vector3(),
  thickness,
});

export const MeshStatic = Strict({
  shape: Type.Literal('mesh'),
  name: Type.Optional(Text(200, { description: 'Shown in messages and the view (default "mesh").' })),
  friction: Type.Optional(Range(0, 10, 'Coefficient of the normal force, where no contact material applies (default 1).')),
  surface: staticCommon.surface,
  color: staticCommon.color,
  vertices: Type.Array(Vector3(), { minItems: 3, maxItems: MAX_MESH_VERTICES, description: `[x, y, z] (m) from center; at most ${MAX_MESH_VERTICES}.` }),
  triangles: Type.Array(vector<Vec3>(3, Type.Integer({ minimum: 0 })), {
    minItems: 1,
    maxItems: MAX_MESH_TRIANGLES,
    description: `[i, j, k]: 0-based indices into vertices, three different ones, counter-clockwise seen from the side the character stands on; at most ${MAX_MESH_TRIANGLES}.`,
  }),
  center: Type.Optional(Vector3({ description: 'Where the vertices\' origin goes (default [0, 0, 0]).' })),
}, { description: 'A triangle mesh: any terrain, overhangs included.' });

/** A sweep's mesh goes through the core's build buffer (SIM_BUILD_DOUBLES): 3 doubles per vertex and 3 per triangle. */
export const MAX_SWEEP_DOUBLES = 65536;

export const SectionSegment = Type.Union([
  Strict({ length: Positive('m along the section.'), slope: Range(-90, 90, 'deg, + up as x grows; 90 or -90: a vertical.') }),
  Strict({ radius: Positive('m.'), to: Range(-90, 90, 'The slope (deg) at the arc\'s end; it starts at the slope before it.') }),
], { description: 'A straight run or a circular arc (drawn in steps of at most 3 degrees, the vertices on the circle).' });

export const SweepStatic = Strict({
  shape: Type.Literal('sweep'),
  ...staticCommon,
  section: Type.Union([
    Type.Array(Vector2({ description: '[x, y]' }), { minItems: 2, description: 'Points [x, y] with x never decreasing (equal x: a vertical), linear between them.' }),
    Strict({
      start: Vector2({ description: '[x, y] where the section starts (the left deck\'s outer edge).' }),
      segments: Type.Array(SectionSegment, { minItems: 1 }),
    }, { description: 'Drawn along +X: straights and arcs from a start point.' }),
  ], { description: 'The cross-section in the X-Y plane, from the left deck over the left wall, the flat bottom and the right wall to the right deck; y is added to the path\'s height.' }),
  path: Type.Union(ProfileStatic.properties.profile.anyOf, {
    description: 'The line the section is swept along, as a profile: [z, y] with z increasing, z and y from center. Its arcs are drawn in steps of at most 3 degrees, its straights in pieces of at most 5 m.',
  }),
  center: Vector3(),
}, {
  description: 'A cross-section swept along a path (a pipe with walls), made into a triangle mesh: the vertex of section point (x, ys) at path point (z, yp) is (x, yp + ys, z) from center. Section points times path points must fit the core\'s build buffer: 3 x (vertices + triangles) at most 65536.',
});

export const TerrainStatic = Type.Union([BoxStatic, PlaneStatic, HeightfieldStatic, ProfileStatic, MeshStatic, SweepStatic]);

export const ContactMaterial = Strict({
  material: Text(40, { description: 'A body material of the scene\'s character.' }),
  surface: Text(40, { description: 'A static\'s surface.' }),
  friction: Type.Union([
    Range(0, 10),
    Strict({ along: Range(0, 10, 'Along the axis.'), across: Range(0, 10, 'At right angles to it.') }),
  ], { description: 'A coefficient of the normal force, or one along the axis and one across it (ODE\'s anisotropic friction).' }),
  axis: Type.Optional(Vector3({ description: 'Body frame, unit: the direction of "along" (default [0, 0, 1], a ski\'s length).' })),
  softErp: Type.Optional(Range(0, 1, 'The surface\'s give (default: the scene\'s contactErp).')),
  softCfm: Type.Optional(Range(0, 1, 'Default: the scene\'s contactCfm.')),
  edge: Type.Optional(Strict({
    up: Type.Optional(Vector3({ description: 'The base\'s normal, body frame, unit and across `axis` (default [0, 1, 0]).' })),
    hold: Range(0, 20, 'Mu across once fully on edge: a lateral hold capped as the snow\'s shear strength caps it (a Coulomb mu of 1 cannot hold a carve).'),
    blend: Vector2({ description: 'Edge angles (degrees) over which mu across rises smoothly from `friction.across` (flat: the board skids) to `hold`.' }),
    catch: Strict({
      slip: Range(0, 20, 'm/s of sideways slide toward the lowered edge (it leads and digs in)...'),
      angle: Range(0, 45, '...with this much roll (degrees) onto it: the edge catches.'),
      friction: Range(0, 20, 'Mu across while it catches: the board pivots on that edge and throws the rider.'),
    }),
  }, { description: 'The edge model (a board or ski on snow): flat skid, edged hold along the body\'s sidecut arc, and a caught edge.' })),
}, { description: 'Friction and give between a body material and a surface.' });

// --- Media, sensors, helpers inside the step ---------------------------------------------------

export const BodyAxis = Strict({
  from: NamePair({ description: 'Two bodies: the axis starts at their midpoint.' }),
  to: Text(200, { description: 'The body it points to.' }),
});

export const Water = Strict({
  surfaceY: Type.Number({ description: 'm.' }),
  density: Range(100, 2000, 'kg/m³.'),
  dragScale: Range(0, 10),
  angularDamping: Range(0, 100, '1/s.'),
  bodyAxis: BodyAxis,
  upperBody: Type.Array(Text(200), { minItems: 1, description: 'Bodies that must all be under water to close the entry cost\'s window.' }),
  outward: Vector3({ description: 'Horizontal unit vector from the shore toward open water.' }),
  color: Type.Optional(Color('Drawn colour (default "#2f7fb8").')),
  extent: Type.Optional(Strict({
    x: Vector2({ description: '[lo, hi] m, lo < hi.' }),
    z: Vector2({ description: '[lo, hi] m, lo < hi.' }),
  }, { description: 'Where the surface is drawn: a pool\'s rectangle (default: out to the horizon). Only the eye sees it; the water\'s forces have no edges.' })),
}, { description: 'Buoyancy and drag below surfaceY; the entry cost integrates bodyAxis\'s angle from head-down vertical.' });

export const Air = Strict({
  density: Range(0.01, 5, 'kg/m³.'),
  wind: Type.Optional(Vector3({ description: 'm/s (default none).' })),
}, { description: 'Air drag on every segment from its drag coefficients.' });

export const Touchdown = Strict({
  bodyAxis: BodyAxis,
  landing: Type.Array(Text(200), { minItems: 1, maxItems: 8, description: 'The bodies a landing is made on (the skis).' }),
  minAir: Type.Optional(Range(0, 10, 's without contact that make a flight (default 0.5).')),
  window: Type.Optional(Range(0, 10, 's after touchdown in which another body\'s contact spoils the landing (default 1).')),
}, { description: 'The touchdown sensor: the first landing after a flight, recorded inside the step.' });

export const RunEnd = Strict({
  after: Type.Union([Type.Literal('submerged'), Type.Literal('landed')], { description: '"submerged" (needs water): the upper body all under water; "landed" (needs touchdown): the touchdown window closed.' }),
  delay: Type.Optional(Range(0, 60, 's after that (default 0).')),
}, { description: 'Where a run ends before its duration, decided inside the step.' });

export const UprightStabilizer = Strict({
  kind: Type.Literal('upright'),
  body: Text(200),
  kp: Range(0, 1e5, 'N·m/rad.'),
  kd: Range(0, 1e4, 'N·m·s/rad.'),
  maxTorque: Range(0.001, 1e5, 'N·m.'),
  on: Type.Optional(Type.Boolean({ description: 'On from the start of every run (default false: off until turned on).' })),
}, { description: 'An external torque tipping the body\'s up axis toward world up (a test rig\'s hold); off until turned on.' });

export const LeanStabilizer = Strict({
  kind: Type.Literal('lean'),
  body: Text(200, { description: 'The body the force acts on (the pelvis).' }),
  ankles: Type.Array(Text(200), { minItems: 2, maxItems: 2, description: 'The left and right feet: each one\'s joint to its parent is an ankle.' }),
  board: Text(200, { description: 'The board: the force acts only while it touches the snow, and never along its axis.' }),
  axis: Vector3({ description: 'The board\'s long axis in its own frame (unit).' }),
  kp: Range(0, 1e5, 'N per rad of lean.'),
  kd: Range(0, 1e4, 'N per rad/s of lean rate.'),
  maxForce: Range(0.001, 1e5, 'N: the bound, so a rider far off balance still falls.'),
  vertical: Type.Optional(Type.Union([Type.Literal('world'), Type.Literal('apparent')], { description: '"world" (default, the paper\'s): the plane through the ankles is vertical; "apparent": vertical in gravity less the centre of mass\'s acceleration, what a rider in a carve or on a pipe\'s wall balances against.' })),
  target: Type.Optional(Type.Union([Type.Literal('upright'), Type.Literal('balance')], { description: '"upright" (default, the paper\'s): the force holds the lean at 0; "balance": at the lean the balance controller\'s target asks for (toward the toes or heels), so the ankles can edge the board and the rider steer.' })),
  on: Type.Optional(Type.Boolean({ description: 'On from the start of every run (default false: off until turned on).' })),
}, { description: 'The paper\'s stabilizing force (section 4.2): a bounded PD force on the pelvis against the lean of the ankles-to-centre-of-mass line out of the vertical plane through both ankles, while the board is on the snow; off until turned on.' });

export const Stabilizer = Type.Union([UprightStabilizer, LeanStabilizer]);

// --- What only the eye sees ---------------------------------------------------------------------

export const Scenery = Strict({
  name: Text(200),
  size: Vector3({ description: 'Full sides (m).' }, Positive()),
  center: Vector3(),
  color: Type.Optional(Color('Default "#c8c8c8".')),
  opacity: Type.Optional(Range(0, 1, 'Default 1.')),
}, { description: 'A box only the eye sees.' });

export const Gate = Strict({
  left: Vector3({ description: 'The foot of the left pole (as the rider goes down), m.' }),
  right: Vector3({ description: 'The foot of the right pole, m.' }),
}, { description: 'A gate: the rider passes it by crossing the line between its poles, and misses it by crossing that line beyond a pole.' });

export const Course = Strict({
  gates: Type.Array(Gate, { minItems: 1, maxItems: 64, description: 'In the order they are to be passed.' }),
}, { description: 'A course to ride (the flags terrain): gates drawn as flags and counted, passed or missed, from the run\'s frames.' });

export const Camera = Strict({
  follow: Text(200, { description: 'The body the camera follows.' }),
  offset: Vector3({ description: 'm from that body.' }),
  fov: Type.Optional(Range(10, 100, 'Vertical field of view, degrees (default 40).')),
  lag: Type.Optional(Range(0, 2, 'Seconds the camera takes to catch up with the body (about 63 %); 0, the default, follows rigidly. A little lag keeps a fast jump readable.')),
  chase: Type.Optional(Range(0, 3, 'A chase camera: the offset is taken in the body\'s heading (its smoothed horizontal velocity; -z behind, +y up), and the camera looks this many seconds of travel ahead of the body. Absent: the offset is in the world\'s axes.')),
  frame: Type.Optional(Strict({
    center: Vector3({ description: 'm: the middle of the motion (its whole arc, take-off to landing or entry).' }),
    radius: Positive('m: how much around it the view holds.'),
    follow: Type.Optional(Range(0, 1, 'How far the aim moves from the centre toward the body (default 0.25).')),
  }, { description: 'The default camera holds this region in view from the offset\'s direction, far enough back to hold it all, and aims only part of the way toward the body: the scene stays still while the athlete crosses it, so the whole arc reads. Absent: the default camera follows the body.' })),
});

export const SceneFile = Strict({
  ...header(SCENE_FORMAT, 1),
  id: Text(200),
  name: Text(200),
  sport: Text(40, { description: 'The sport module that judges the scene (web/src/sports/index.ts); without one, nothing does.' }),
  description: Description,
  character: Text(200, { description: 'Path of the character file under public/models/.' }),
  palette: Text(200, { description: 'Path of the palette file under public/models/.' }),
  physics: Physics,
  duration: Range(0.1, 120, 'Longest run, simulated seconds.'),
  placements: Type.Record(Type.String(), Placement, { minProperties: 1, description: 'Named start placements.', errorMessage: 'needs at least one placement' }),
  defaultPlacement: Text(200, { description: 'One of the placements.' }),
  statics: Type.Array(TerrainStatic, { maxItems: 32, description: 'The terrain the character touches.' }),
  contactMaterials: Type.Optional(Type.Array(ContactMaterial, { maxItems: 64 })),
  scenery: Type.Optional(Type.Array(Scenery, { maxItems: 64 })),
  water: Type.Optional(Water),
  air: Type.Optional(Air),
  touchdown: Type.Optional(Touchdown),
  stabilizer: Type.Optional(Stabilizer),
  runEnd: Type.Optional(RunEnd),
  course: Type.Optional(Course),
  camera: Camera,
}, {
  title: 'Airtime scene',
  description: 'The physics settings, where the character starts, the terrain it touches, contact materials, water and air, the sensors, and what only the eye sees (web/src/model/scene.ts, parseScene). Rules JSON Schema cannot state, which parseScene and the scene loader also enforce: defaultPlacement names a placement; normals, axes, runs and water.outward are unit vectors (outward horizontal); a height field\'s rows are all of one length, at most 65536 samples; a profile\'s z increases; a mesh\'s triangle indices are in range and distinct; a sweep\'s section never goes back in x, its path\'s z increases, and its mesh fits the core\'s build buffer; at most 16 surface names, and every contact material names a static\'s surface and a material of the character; each material and surface pair has one row; runEnd "submerged" needs water and "landed" the touchdown sensor; body names are the character\'s.',
});

export type SceneFile = Static<typeof SceneFile>;
export type StaticFile = Static<typeof TerrainStatic>;
