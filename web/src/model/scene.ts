// Scene files (public/models/scenes/*.json): the physics settings, the static surroundings the
// character touches, optional water, where the character starts, and what only the eye sees.
// The file's structure is schema/scene.ts; this turns it into what the core is given.
import type { Static } from '@sinclair/typebox';
import type { CharacterDef } from './character';
import { fieldPath, ModelError, readDocument } from './check';
import { detCos, detSin } from './detmath';
import {
  MAX_HEIGHT_SAMPLES, MAX_SWEEP_DOUBLES, SCENE_FORMAT, SceneFile, type Camera, type HeightfieldStatic, type Physics, type ProfileStatic,
  type RunEnd, type Scenery, type Stabilizer, type SweepStatic, type Air, type ContactMaterial,
} from './schema/scene';

export { MAX_HEIGHT_SAMPLES, MAX_MESH_TRIANGLES, MAX_MESH_VERTICES, MAX_SWEEP_DOUBLES } from './schema/scene';

interface StaticCommon {
  name: string;
  friction: number;
  /** The surface the contact materials name (snow, ice...); none: the scene's contact settings. */
  surface?: string;
  color: string;
}

/** A grid of heights over the XZ plane, centred on `center`: row r at z = -depth/2 + r * depth/(rows-1),
 *  column c at x = -width/2 + c * width/(columns-1); `heights[r * columns + c]` is the height above center. */
export interface HeightGrid {
  width: number;
  depth: number;
  columns: number;
  rows: number;
  heights: Float64Array;
  thickness: number;
}

export type StaticDef =
  | (StaticCommon & { shape: 'box'; size: [number, number, number]; center: [number, number, number] })
  | (StaticCommon & { shape: 'plane'; normal: [number, number, number]; offset: number })
  | (StaticCommon & { shape: 'heightfield'; center: [number, number, number]; grid: HeightGrid })
  /** A triangle mesh: `vertices` flat x,y,z (m from center), `triangles` flat i,j,k (0-based vertex
   *  indices, counter-clockwise seen from the side the character stands on). `lines`, from a sweep:
   *  polylines flat x,y,z in world coordinates (center added) along the top edge of each vertical
   *  of its section (the copings: the lips of a pipe's walls), for the view to draw; the core never sees them. */
  | ({ shape: 'mesh'; center: [number, number, number]; vertices: number[]; triangles: number[]; lines?: number[][] } & StaticCommon);

/** Friction and give between a body material and a surface; `axis` (body frame) is the direction
 *  of `along` (a ski's length), `across` holds every other way. */
export interface ContactMaterialDef {
  material: string;
  surface: string;
  along: number;
  across: number;
  axis: [number, number, number];
  softErp: number;
  softCfm: number;
  /** The edge model, angles in radians (see the schema's `edge`). */
  edge?: { up: [number, number, number]; hold: number; blendFrom: number; blendTo: number; catchSlip: number; catchAngle: number; catchMu: number };
}

/** A box only the eye sees, with its colour and opacity filled in. */
export type SceneryDef = Required<Static<typeof Scenery>>;

export interface PlacementDef {
  position: [number, number, number];
  /** Radians about +Y; 0 faces +Z. */
  yaw: number;
  /** Radians about the character's left (+X before the yaw): + leans forward, square to a slope. */
  pitch: number;
  /** Unit direction a start action's offset moves the placement along (down an in-run). */
  run?: [number, number, number];
}

export interface TouchdownDef {
  /** The body axis compared with the ground's normal at touchdown: from the midpoint of two bodies to a third. */
  axisFrom: [string, string];
  axisTo: string;
  /** The bodies a landing is made on (the skis). */
  landing: string[];
  /** Seconds without contact that make a flight. */
  minAir: number;
  /** Seconds after touchdown in which another body's contact spoils the landing. */
  window: number;
}

export interface WaterDef {
  surfaceY: number;
  density: number;
  dragScale: number;
  angularDamping: number;
  /** The body axis whose angle from head-down vertical the entry cost integrates. */
  axisFrom: [string, string];
  axisTo: string;
  /** Bodies that must all be under water to close the cost window. */
  upperBody: string[];
  /** Horizontal unit vector from the shore toward open water: a judge's "facing the water". */
  outward: [number, number, number];
  color: string;
  /** Where the surface is drawn (world x and z ranges); undefined: to the horizon. */
  extent?: { x: [number, number]; z: [number, number] };
}

export interface SceneDef {
  id: string;
  name: string;
  sport: string;
  character: string;
  palette: string;
  /** solverIterations: 0 runs ODE's direct dWorldStep, n > 0 dWorldQuickStep with n iterations. */
  /** jointErp: the share of a joint's separation corrected per step. */
  physics: Static<typeof Physics>;
  /** Longest run, simulated seconds. */
  duration: number;
  placements: Record<string, PlacementDef>;
  defaultPlacement: string;
  statics: StaticDef[];
  contactMaterials: ContactMaterialDef[];
  scenery: SceneryDef[];
  /** Gates to ride through, in order (the flags terrain); drawn as flags, counted from the frames. */
  course?: { gates: { left: [number, number, number]; right: [number, number, number] }[] };
  water?: WaterDef;
  /** Where a run ends before its duration, decided inside the step (the core's sim_set_run_end):
   *  `delay` seconds after the upper body is under water, or after the touchdown window closes. */
  runEnd?: Required<Static<typeof RunEnd>>;
  /** The stabilizer (the core's sim_set_stabilizer): the paper's lean force, or an upright torque. */
  stabilizer?: Static<typeof Stabilizer>;
  /** A touchdown sensor (the core's sim_set_touchdown_sensor): the landing after a flight. */
  touchdown?: TouchdownDef;
  /** Air drag on every segment (see the core's sim_set_air); none: no drag in the air. */
  air?: Required<Static<typeof Air>>;
  camera: Required<Omit<Static<typeof Camera>, 'chase' | 'frame'>> & { chase?: number; frame?: { center: [number, number, number]; radius: number; follow: number } };
}

const DEG = Math.PI / 180;
/** The core's limit (airtime_sim.h): SIM_MAX_SURFACES. */
export const MAX_SURFACES = 16;

type Path = (string | number)[];
type Fail = (problem: string, ...path: Path) => never;

/**
 * A profile drawn as a rider meets it: from `start` [z, y], `segments` of straight runs
 * {length (m along the ground), slope (deg, + up as z grows)} and arcs {radius, to: the slope
 * (deg) at the arc's end}, the slope carrying on from the segment before (the first starts at
 * the first straight's slope, or 0). Arcs are drawn in 1 degree steps. The trigonometry is
 * detmath's, so the browser and Node sample the same heights to the bit.
 */
function profileFromSegments(pf: Exclude<Static<typeof ProfileStatic>['profile'], unknown[]>): number[][] {
  let [z, y] = pf.start;
  const out: number[][] = [[z, y]];
  let slope: number | undefined;
  for (const sf of pf.segments) {
    if ('length' in sf) {
      const length = sf.length;
      slope = sf.slope * DEG;
      z += length * detCos(slope);
      y += length * detSin(slope);
      out.push([z, y]);
    } else {
      const radius = sf.radius;
      const to = sf.to * DEG;
      const from = slope ?? 0;
      const steps = Math.max(1, Math.ceil(Math.abs(to - from) / DEG));
      for (let k = 1; k <= steps; k++) {
        // An arc of the given radius: each step runs radius * dTheta at the mean slope of the step.
        const a = from + ((to - from) * (k - 0.5)) / steps;
        const run = (radius * Math.abs(to - from)) / steps;
        z += run * detCos(a);
        y += run * detSin(a);
        out.push([z, y]);
      }
      slope = to;
    }
  }
  return out;
}

/** A height field given sample by sample: "size": [width, depth], "heights": rows of columns. */
function heightGrid(f: Static<typeof HeightfieldStatic>, thickness: number, fail: Fail, at: Path): HeightGrid {
  const [width, depth] = f.size;
  const rows = f.heights;
  const columns = rows[0].length;
  rows.forEach((r, i) => {
    if (r.length !== columns) fail(`every row needs ${columns} heights (as row 0), got ${r.length}`, ...at, 'heights', i);
  });
  if (columns * rows.length > MAX_HEIGHT_SAMPLES) fail(`at most ${MAX_HEIGHT_SAMPLES} samples, got ${columns * rows.length}`, ...at, 'heights');
  return { width, depth, columns, rows: rows.length, heights: Float64Array.from(rows.flat()), thickness };
}

/**
 * A profile swept across its width (X): "profile" is a list of [z, y] points with z increasing, the
 * ground's height along the run; "size": [width, spacing] samples it every `spacing` metres in z
 * (linear between points). A slope, a kicker, a landing hill: anything without overhangs.
 */
function sweptProfile(f: Static<typeof ProfileStatic>, thickness: number, fail: Fail, at: Path): { grid: HeightGrid; midZ: number } {
  const [width, spacing] = f.size;
  if (!(width > 0)) fail('width must be positive', ...at, 'size');
  if (!(spacing >= 0.01)) fail(`the sample spacing must be at least 0.01 m, got ${spacing}`, ...at, 'size');
  const pf = f.profile;
  const points = Array.isArray(pf) ? pf : profileFromSegments(pf);
  points.forEach((p, i) => {
    if (i > 0 && !(p[0] > points[i - 1][0])) {
      const where = Array.isArray(pf) ? ['profile', i] : ['profile', 'segments'];
      fail(`z must increase along the profile (${p[0].toFixed(3)} after ${points[i - 1][0].toFixed(3)})`, ...at, ...where);
    }
  });
  const z0 = points[0][0], z1 = points[points.length - 1][0];
  const rows = Math.round((z1 - z0) / spacing) + 1;
  if (rows * 2 > MAX_HEIGHT_SAMPLES) fail(`the spacing gives ${rows} rows: at most ${MAX_HEIGHT_SAMPLES / 2}`, ...at, 'size');
  const heights = new Float64Array(rows * 2);
  let seg = 0;
  for (let r = 0; r < rows; r++) {
    const z = z0 + ((z1 - z0) * r) / (rows - 1);
    while (seg < points.length - 2 && z > points[seg + 1][0]) seg++;
    const [za, ya] = points[seg], [zb, yb] = points[seg + 1];
    const y = ya + ((yb - ya) * (z - za)) / (zb - za);
    heights[2 * r] = heights[2 * r + 1] = y;
  }
  return { grid: { width, depth: z1 - z0, columns: 2, rows, heights, thickness }, midZ: (z0 + z1) / 2 };
}

/** A sweep's arcs are drawn in steps of at most this, its straights in pieces of at most SWEEP_PIECE m. */
const SWEEP_STEP = 3 * DEG;
const SWEEP_PIECE = 5;

type Drawn = { start: [number, number]; segments: ({ length: number; slope: number } | { radius: number; to: number })[] };

/**
 * The polyline [u, v] of a drawn line (a sweep's section, u = x, or its path, u = z), as
 * profileFromSegments reads one, but finer-grained and with the arcs' vertices on the circle: each
 * arc step is the chord 2 R sin(dTheta / 2) at the step's mean slope, in steps of at most 3
 * degrees; each straight is split into equal pieces of at most 5 m, and one at 90 or -90 degrees
 * is exactly vertical. The trigonometry is detmath's (the same bits in Node and the browser).
 */
export function sweepLineFromSegments(d: Drawn): number[][] {
  let [u, v] = d.start;
  const out: number[][] = [[u, v]];
  let slope: number | undefined;
  for (const sf of d.segments) {
    if ('length' in sf) {
      slope = sf.slope * DEG;
      const vertical = Math.abs(sf.slope) === 90;
      const du = vertical ? 0 : sf.length * detCos(slope), dv = vertical ? Math.sign(sf.slope) * sf.length : sf.length * detSin(slope);
      const n = Math.max(1, Math.ceil(sf.length / SWEEP_PIECE));
      for (let k = 1; k < n; k++) out.push([u + (du * k) / n, v + (dv * k) / n]);
      u += du;
      v += dv;
      out.push([u, v]);
    } else {
      const to = sf.to * DEG;
      const from = slope ?? 0;
      slope = to;
      if (to === from) continue; // no turn: no point (a repeated one would make flat triangles)
      const steps = Math.max(1, Math.ceil(Math.abs(to - from) / SWEEP_STEP - 1e-9));
      const chord = 2 * sf.radius * detSin(Math.abs(to - from) / (2 * steps));
      for (let k = 1; k <= steps; k++) {
        const a = from + ((to - from) * (k - 0.5)) / steps;
        u += chord * detCos(a);
        v += chord * detSin(a);
        out.push([u, v]);
      }
    }
  }
  return out;
}

/** Points given one by one, each gap split into equal pieces of at most 5 m. */
function splitPoints(points: number[][]): number[][] {
  const out: number[][] = [[points[0][0], points[0][1]]];
  for (let i = 1; i < points.length; i++) {
    const [u0, v0] = points[i - 1], [u1, v1] = points[i];
    // Math.sqrt is correctly rounded (hypot is not): the same piece count everywhere.
    const n = Math.max(1, Math.ceil(Math.sqrt((u1 - u0) * (u1 - u0) + (v1 - v0) * (v1 - v0)) / SWEEP_PIECE - 1e-9));
    for (let k = 1; k <= n; k++) out.push(k === n ? [u1, v1] : [u0 + ((u1 - u0) * k) / n, v0 + ((v1 - v0) * k) / n]);
  }
  return out;
}

/**
 * A cross-section (X-Y) swept along a path (Y-Z) into a triangle mesh: the vertex of section point
 * i (x, ys) at path point j (z, yp) is vertices[j * sectionPoints + i] = (x, yp + ys, z). Each quad
 * between two section and two path points is two triangles counter-clockwise seen from above, or
 * from the inside of a vertical: the side a rider stands on. The section's x never decreases (equal:
 * a vertical); the path's z increases. The lines follow the top of each vertical along the path.
 */
function sweptSection(f: Static<typeof SweepStatic>, fail: Fail, at: Path): { vertices: number[]; triangles: number[]; lines: number[][] } {
  const sf = f.section, pf = f.path;
  if (Array.isArray(sf)) {
    sf.forEach((p, i) => {
      if (i === 0) return;
      if (p[0] < sf[i - 1][0]) fail(`x must never decrease across the section (${p[0]} after ${sf[i - 1][0]})`, ...at, 'section', i);
      if (p[0] === sf[i - 1][0] && p[1] === sf[i - 1][1]) fail('the point repeats the one before it', ...at, 'section', i);
    });
  }
  if (Array.isArray(pf)) {
    pf.forEach((p, i) => {
      if (i > 0 && !(p[0] > pf[i - 1][0])) fail(`z must increase along the path (${p[0]} after ${pf[i - 1][0]})`, ...at, 'path', i);
    });
  }
  const section = Array.isArray(sf) ? splitPoints(sf) : sweepLineFromSegments(sf);
  const path = Array.isArray(pf) ? splitPoints(pf) : sweepLineFromSegments(pf);
  const ns = section.length, np = path.length;
  const nv = ns * np, nt = 2 * (ns - 1) * (np - 1);
  if (3 * (nv + nt) > MAX_SWEEP_DOUBLES) {
    fail(`${ns} section points x ${np} path points make ${nv} vertices and ${nt} triangles: 3 x (vertices + triangles) = ${3 * (nv + nt)} numbers, more than the core's build buffer of ${MAX_SWEEP_DOUBLES}; use fewer or longer pieces`,
      ...at, np >= ns ? 'path' : 'section');
  }
  const vertices: number[] = [];
  for (const [z, yp] of path) for (const [x, ys] of section) vertices.push(x, yp + ys, z);
  const triangles: number[] = [];
  for (let j = 0; j + 1 < np; j++) {
    for (let i = 0; i + 1 < ns; i++) {
      // a and b along +x at path point j, d and c the same at j + 1: (a d c) and (a c b) face +y.
      const a = j * ns + i, b = a + 1, d = a + ns, c = d + 1;
      triangles.push(a, d, c, a, c, b);
    }
  }
  // The top of each run of vertical pieces: the coping of a pipe's wall.
  const lines: number[][] = [];
  const [cx, cy, cz] = f.center;
  for (let i = 0; i + 1 < ns; i++) {
    if (section[i + 1][0] !== section[i][0]) continue;
    let e = i + 1;
    while (e + 1 < ns && section[e + 1][0] === section[i][0]) e++;
    const top = section[e][1] > section[i][1] ? section[e] : section[i];
    lines.push(path.flatMap(([z, yp]) => [cx + top[0], cy + yp + top[1], cz + z]));
    i = e - 1;
  }
  return { vertices, triangles, lines };
}

const isUnit = (v: number[], tolerance = 1e-6) => Math.abs(Math.hypot(...v) - 1) <= tolerance;

export function parseScene(file: string, text: string): SceneDef {
  const doc = readDocument(file, text, SceneFile, SCENE_FORMAT, 1);
  const fail: Fail = (problem, ...path) => {
    throw new ModelError(file, fieldPath(...path), problem);
  };
  const physics = { ...doc.physics };
  const placements: Record<string, PlacementDef> = {};
  for (const [key, p] of Object.entries(doc.placements)) {
    if (p.run && !isUnit(p.run)) fail('must be a unit vector', 'placements', key, 'run');
    placements[key] = { position: p.position, yaw: p.yaw * DEG, pitch: (p.pitch ?? 0) * DEG, run: p.run };
  }
  const defaultPlacement = doc.defaultPlacement;
  if (!placements[defaultPlacement]) fail(`no placement named "${defaultPlacement}"`, 'defaultPlacement');

  const statics = doc.statics.map((f, i): StaticDef => {
    const at = ['statics', i];
    if (f.shape === 'mesh') {
      const n = f.vertices.length;
      f.triangles.forEach((t, k) => {
        const bad = t.find((v) => v >= n);
        if (bad !== undefined) fail(`vertex index ${bad} is out of range: the mesh has ${n} vertices (0 to ${n - 1})`, ...at, 'triangles', k);
        if (t[0] === t[1] || t[1] === t[2] || t[0] === t[2]) fail(`a triangle needs three different vertices, got [${t.join(', ')}]`, ...at, 'triangles', k);
      });
      return {
        name: f.name ?? 'mesh',
        friction: f.friction ?? 1,
        surface: f.surface,
        color: f.color ?? '#9aa4ad',
        shape: 'mesh',
        center: f.center ?? [0, 0, 0],
        vertices: f.vertices.flat(),
        triangles: f.triangles.flat(),
      };
    }
    const common: StaticCommon = { name: f.name, friction: f.friction, surface: f.surface, color: f.color ?? '#9aa4ad' };
    if (f.shape === 'sweep') return { ...common, shape: 'mesh', center: f.center, ...sweptSection(f, fail, at) };
    if (f.shape === 'box') return { ...common, shape: f.shape, size: f.size, center: f.center };
    if (f.shape === 'plane') {
      if (!isUnit(f.normal)) fail('must be a unit vector', ...at, 'normal');
      return { ...common, shape: f.shape, normal: f.normal, offset: f.offset };
    }
    const thickness = f.thickness ?? 1;
    if (f.shape === 'heightfield') return { ...common, shape: f.shape, center: f.center, grid: heightGrid(f, thickness, fail, at) };
    // A profile's z values are along the run from `center`: the grid's middle sits at their middle.
    const { grid, midZ } = sweptProfile(f, thickness, fail, at);
    return { ...common, shape: 'heightfield', center: [f.center[0], f.center[1], f.center[2] + midZ], grid };
  });
  const surfaces = new Set(statics.flatMap((s) => (s.surface ? [s.surface] : [])));
  if (surfaces.size > MAX_SURFACES) fail(`at most ${MAX_SURFACES} surface names, got ${surfaces.size}`, 'statics');

  const contactMaterials = (doc.contactMaterials ?? []).map((f, i): ContactMaterialDef => {
    if (!surfaces.has(f.surface)) fail(`no static has surface "${f.surface}" (surfaces: ${[...surfaces].join(', ') || 'none'})`, 'contactMaterials', i, 'surface');
    const [along, across] = typeof f.friction === 'number' ? [f.friction, f.friction] : [f.friction.along, f.friction.across];
    const axis = f.axis ?? [0, 0, 1];
    if (!isUnit(axis)) fail('must be a unit vector', 'contactMaterials', i, 'axis');
    return {
      material: f.material,
      surface: f.surface,
      along,
      across,
      axis,
      softErp: f.softErp ?? physics.contactErp,
      softCfm: f.softCfm ?? physics.contactCfm,
      edge: f.edge && edgeModel(f.edge, axis, (problem, ...path) => fail(problem, 'contactMaterials', i, 'edge', ...path)),
    };
  });
  const pairs = new Set<string>();
  contactMaterials.forEach((m, i) => {
    const key = `${m.material}|${m.surface}`;
    if (pairs.has(key)) fail(`a second row for material "${m.material}" on surface "${m.surface}"`, 'contactMaterials', i);
    pairs.add(key);
  });

  const scenery = (doc.scenery ?? []).map((f): SceneryDef => ({
    name: f.name,
    size: f.size,
    center: f.center,
    color: f.color ?? '#c8c8c8',
    opacity: f.opacity ?? 1,
  }));

  let water: WaterDef | undefined;
  const wf = doc.water;
  if (wf) {
    const outward = wf.outward;
    if (outward[1] !== 0 || !isUnit(outward, 1e-9)) fail('must be a horizontal unit vector', 'water', 'outward');
    water = {
      surfaceY: wf.surfaceY,
      density: wf.density,
      dragScale: wf.dragScale,
      angularDamping: wf.angularDamping,
      axisFrom: [wf.bodyAxis.from[0], wf.bodyAxis.from[1]],
      axisTo: wf.bodyAxis.to,
      upperBody: [...wf.upperBody],
      outward,
      color: wf.color ?? '#2f7fb8',
      extent: wf.extent,
    };
    for (const axis of ['x', 'z'] as const) {
      const r = wf.extent?.[axis];
      if (r && !(r[0] < r[1])) fail(`lo must be below hi, got [${r[0]}, ${r[1]}]`, 'water', 'extent', axis);
    }
  }
  const tf = doc.touchdown;
  const touchdown = tf && {
    axisFrom: [tf.bodyAxis.from[0], tf.bodyAxis.from[1]] as [string, string],
    axisTo: tf.bodyAxis.to,
    landing: [...tf.landing],
    minAir: tf.minAir ?? 0.5,
    window: tf.window ?? 1,
  };
  const ref = doc.runEnd;
  const runEnd = ref && { after: ref.after, delay: ref.delay ?? 0 };
  if (runEnd?.after === 'submerged' && !doc.water) fail('"submerged" needs the scene\'s water', 'runEnd', 'after');
  if (runEnd?.after === 'landed' && !doc.touchdown) fail('"landed" needs the scene\'s touchdown sensor', 'runEnd', 'after');
  const sf = doc.stabilizer;
  if (sf?.kind === 'lean' && !isUnit(sf.axis)) fail('must be a unit vector', 'stabilizer', 'axis');
  const stabilizer = sf && { ...sf };
  const af = doc.air;
  const air = af && { density: af.density, wind: af.wind ?? [0, 0, 0] };
  return {
    id: doc.id,
    name: doc.name,
    // The sport module of this id judges the scene (web/src/sports/index.ts); without one, nothing does.
    sport: doc.sport,
    character: doc.character,
    palette: doc.palette,
    physics,
    duration: doc.duration,
    placements,
    defaultPlacement,
    statics,
    contactMaterials,
    scenery,
    course: doc.course && { gates: doc.course.gates.map((g) => ({ left: [...g.left] as [number, number, number], right: [...g.right] as [number, number, number] })) },
    water,
    touchdown,
    stabilizer,
    runEnd,
    air,
    camera: {
      follow: doc.camera.follow, offset: doc.camera.offset, fov: doc.camera.fov ?? 40, lag: doc.camera.lag ?? 0, chase: doc.camera.chase,
      frame: doc.camera.frame && { center: doc.camera.frame.center, radius: doc.camera.frame.radius, follow: doc.camera.frame.follow ?? 0.25 },
    },
  };
}

/** Checks the scene's references to body names against its character. */
export function checkSceneAgainstCharacter(file: string, scene: SceneDef, character: CharacterDef): void {
  const names = new Set(character.bodies.map((b) => b.name));
  const need = (n: string, where: string) => {
    if (!names.has(n)) throw new ModelError(file, where, `no body named "${n}" in character "${character.name}"`);
  };
  need(scene.camera.follow, 'camera.follow');
  const materials = new Set(character.bodies.flatMap((b) => (b.material ? [b.material] : [])));
  scene.contactMaterials.forEach((m, i) => {
    if (!materials.has(m.material))
      throw new ModelError(file, `contactMaterials[${i}].material`, `no body of character "${character.name}" is made of "${m.material}" (materials: ${[...materials].join(', ') || 'none'})`);
  });
  if (scene.stabilizer) {
    need(scene.stabilizer.body, 'stabilizer.body');
    if (scene.stabilizer.kind === 'lean') {
      scene.stabilizer.ankles.forEach((n, i) => need(n, `stabilizer.ankles[${i}]`));
      need(scene.stabilizer.board, 'stabilizer.board');
    }
  }
  if (scene.touchdown) {
    scene.touchdown.axisFrom.forEach((n) => need(n, 'touchdown.bodyAxis.from'));
    need(scene.touchdown.axisTo, 'touchdown.bodyAxis.to');
    scene.touchdown.landing.forEach((n) => need(n, 'touchdown.landing'));
  }
  if (scene.water) {
    scene.water.axisFrom.forEach((n) => need(n, 'water.bodyAxis.from'));
    need(scene.water.axisTo, 'water.bodyAxis.to');
    scene.water.upperBody.forEach((n) => need(n, 'water.upperBody'));
  }
}

function edgeModel(e: NonNullable<Static<typeof ContactMaterial>['edge']>, axis: number[], fail: Fail): ContactMaterialDef['edge'] {
  const up = e.up ?? [0, 1, 0];
  if (!isUnit(up)) fail('must be a unit vector', 'up');
  if (Math.abs(up[0] * axis[0] + up[1] * axis[1] + up[2] * axis[2]) > 1e-6) fail('must be at right angles to the material\'s axis', 'up');
  const [from, to] = e.blend;
  if (!(from >= 0 && to > from && to <= 90)) fail(`needs 0 <= from < to <= 90 degrees, got [${from}, ${to}]`, 'blend');
  return { up, hold: e.hold, blendFrom: from * DEG, blendTo: to * DEG, catchSlip: e.catch.slip, catchAngle: e.catch.angle * DEG, catchMu: e.catch.friction };
}
