// Scene files (public/models/scenes/*.json): the physics settings, the static surroundings the
// character touches, optional water, where the character starts, and what only the eye sees.
import type { CharacterDef } from './character';
import { Field, ModelError, parseJson } from './check';
import { detCos, detSin } from './detmath';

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
  | (StaticCommon & { shape: 'heightfield'; center: [number, number, number]; grid: HeightGrid });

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
}

export interface SceneryDef {
  name: string;
  size: [number, number, number];
  center: [number, number, number];
  color: string;
  opacity: number;
}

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
}

export interface SceneDef {
  id: string;
  name: string;
  sport: string;
  character: string;
  palette: string;
  /** solverIterations: 0 runs ODE's direct dWorldStep, n > 0 dWorldQuickStep with n iterations. */
  /** jointErp: the share of a joint's separation corrected per step. */
  physics: { dt: number; gravity: number; contactErp: number; contactCfm: number; jointErp: number; maxSpeed: number; solverIterations: number };
  /** Longest run, simulated seconds. */
  duration: number;
  placements: Record<string, PlacementDef>;
  defaultPlacement: string;
  statics: StaticDef[];
  contactMaterials: ContactMaterialDef[];
  scenery: SceneryDef[];
  water?: WaterDef;
  /** Where a run ends before its duration, decided inside the step (the core's sim_set_run_end):
   *  `delay` seconds after the upper body is under water, or after the touchdown window closes. */
  runEnd?: { after: 'submerged' | 'landed'; delay: number };
  /** The stabilizer (the core's sim_set_stabilizer): an external torque holding one body upright. */
  stabilizer?: { body: string; kp: number; kd: number; maxTorque: number };
  /** A touchdown sensor (the core's sim_set_touchdown_sensor): the landing after a flight. */
  touchdown?: TouchdownDef;
  /** Air drag on every segment (see the core's sim_set_air); none: no drag in the air. */
  air?: { density: number; wind: [number, number, number] };
  camera: { follow: string; offset: [number, number, number] };
}

const DEG = Math.PI / 180;
/** The core's limits (airtime_sim.h): SIM_MAX_SURFACES, SIM_BUILD_DOUBLES. */
export const MAX_SURFACES = 16;
export const MAX_HEIGHT_SAMPLES = 65536;

/**
 * A profile drawn as a rider meets it: from `start` [z, y], `segments` of straight runs
 * {length (m along the ground), slope (deg, + up as z grows)} and arcs {radius, to: the slope
 * (deg) at the arc's end}, the slope carrying on from the segment before (the first starts at
 * the first straight's slope, or 0). Arcs are drawn in 1 degree steps. The trigonometry is
 * detmath's, so the browser and Node sample the same heights to the bit.
 */
function profileFromSegments(pf: Field): number[][] {
  pf.object(['start', 'segments']);
  let [z, y] = pf.get('start').vec(2);
  const out: number[][] = [[z, y]];
  let slope: number | undefined;
  for (const sf of pf.get('segments').array(1)) {
    sf.object(['length', 'slope', 'radius', 'to']);
    if (sf.has('length')) {
      const length = sf.get('length').positive();
      slope = sf.get('slope').number(-89, 89) * DEG;
      z += length * detCos(slope);
      y += length * detSin(slope);
      out.push([z, y]);
    } else {
      const radius = sf.get('radius').positive();
      const to = sf.get('to').number(-89, 89) * DEG;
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
function heightGrid(f: Field, thickness: number): HeightGrid {
  const [width, depth] = f.get('size').vec(2);
  if (!(width > 0 && depth > 0)) f.get('size').fail('width and depth must be positive');
  const rowFields = f.get('heights').array(2);
  const rows = rowFields.map((r) => r.array(2).map((v) => v.number()));
  const columns = rows[0].length;
  rows.forEach((r, i) => {
    if (r.length !== columns) rowFields[i].fail(`every row needs ${columns} heights (as row 0), got ${r.length}`);
  });
  if (columns * rows.length > MAX_HEIGHT_SAMPLES) f.get('heights').fail(`at most ${MAX_HEIGHT_SAMPLES} samples, got ${columns * rows.length}`);
  return { width, depth, columns, rows: rows.length, heights: Float64Array.from(rows.flat()), thickness };
}

/**
 * A profile swept across its width (X): "profile" is a list of [z, y] points with z increasing, the
 * ground's height along the run; "size": [width, spacing] samples it every `spacing` metres in z
 * (linear between points). A slope, a kicker, a landing hill: anything without overhangs.
 */
function sweptProfile(f: Field, thickness: number): { grid: HeightGrid; midZ: number } {
  const [width, spacing] = f.get('size').vec(2);
  if (!(width > 0)) f.get('size').fail('width must be positive');
  if (!(spacing >= 0.01)) f.get('size').fail(`the sample spacing must be at least 0.01 m, got ${spacing}`);
  const pf = f.get('profile');
  const points = Array.isArray(pf.value) ? pf.array(2).map((p) => p.vec(2)) : profileFromSegments(pf);
  points.forEach((p, i) => {
    if (i > 0 && !(p[0] > points[i - 1][0])) {
      const where = Array.isArray(pf.value) ? pf.array()[i] : pf.get('segments');
      where.fail(`z must increase along the profile (${p[0].toFixed(3)} after ${points[i - 1][0].toFixed(3)})`);
    }
  });
  const z0 = points[0][0], z1 = points[points.length - 1][0];
  const rows = Math.round((z1 - z0) / spacing) + 1;
  if (rows * 2 > MAX_HEIGHT_SAMPLES) f.get('size').fail(`the spacing gives ${rows} rows: at most ${MAX_HEIGHT_SAMPLES / 2}`);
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

function color(f: Field | undefined, fallback: string): string {
  if (!f) return fallback;
  const c = f.string(20);
  if (!/^#[0-9a-fA-F]{6}$/.test(c)) f.fail(`expected a colour like "#3a7bd5", got "${c}"`);
  return c;
}

export function parseScene(file: string, text: string): SceneDef {
  const root = parseJson(file, text);
  root.header('airtime-scene', 1); // before the field check: a wrong kind of file should say so
  root.object([
    'format', 'version', 'id', 'name', 'sport', 'description', 'character', 'palette', 'physics', 'duration',
    'placements', 'defaultPlacement', 'statics', 'contactMaterials', 'scenery', 'water', 'air', 'touchdown', 'stabilizer', 'runEnd', 'camera',
  ]);
  const pf = root.get('physics').object(['dt', 'gravity', 'contactErp', 'contactCfm', 'jointErp', 'maxSpeed', 'solverIterations']);
  const physics = {
    dt: pf.get('dt').number(1e-5, 0.01),
    gravity: pf.get('gravity').number(-100, 0),
    contactErp: pf.get('contactErp').number(0, 1),
    contactCfm: pf.get('contactCfm').number(0, 1),
    jointErp: pf.get('jointErp').number(0.01, 1),
    maxSpeed: pf.get('maxSpeed').number(1, 1000),
    solverIterations: pf.get('solverIterations').integer(0, 500),
  };
  const placements: Record<string, PlacementDef> = {};
  const plf = root.get('placements');
  for (const key of plf.keys()) {
    const p = plf.get(key).object(['position', 'yaw', 'pitch', 'run']);
    const run = p.opt('run')?.vec(3) as [number, number, number] | undefined;
    if (run && Math.abs(Math.hypot(...run) - 1) > 1e-6) p.get('run').fail('must be a unit vector');
    placements[key] = {
      position: p.get('position').vec(3) as [number, number, number],
      yaw: p.get('yaw').number(-360, 360) * DEG,
      pitch: (p.opt('pitch')?.number(-80, 80) ?? 0) * DEG,
      run,
    };
  }
  if (Object.keys(placements).length === 0) plf.fail('needs at least one placement');
  const defaultPlacement = root.get('defaultPlacement').string();
  if (!placements[defaultPlacement]) root.get('defaultPlacement').fail(`no placement named "${defaultPlacement}"`);

  const statics = root.get('statics').array(0, 32).map((f): StaticDef => {
    f.object(['name', 'shape', 'size', 'center', 'normal', 'offset', 'friction', 'surface', 'color', 'heights', 'profile', 'thickness']);
    const shape = f.get('shape').oneOf(['box', 'plane', 'heightfield', 'profile'] as const);
    const common: StaticCommon = {
      name: f.get('name').string(),
      friction: f.get('friction').number(0, 10),
      surface: f.opt('surface')?.string(40),
      color: color(f.opt('color'), '#9aa4ad'),
    };
    if (shape === 'box') {
      const size = f.get('size').vec(3) as [number, number, number];
      if (size.some((s) => !(s > 0))) f.get('size').fail('box sides must be positive');
      return { ...common, shape, size, center: f.get('center').vec(3) as [number, number, number] };
    }
    if (shape === 'plane') {
      const normal = f.get('normal').vec(3) as [number, number, number];
      const len = Math.hypot(...normal);
      if (Math.abs(len - 1) > 1e-6) f.get('normal').fail('must be a unit vector');
      return { ...common, shape, normal, offset: f.get('offset').number() };
    }
    const center = f.get('center').vec(3) as [number, number, number];
    const thickness = f.opt('thickness')?.number(0.01, 1000) ?? 1;
    if (shape === 'heightfield') return { ...common, shape, center, grid: heightGrid(f, thickness) };
    // A profile's z values are along the run from `center`: the grid's middle sits at their middle.
    const { grid, midZ } = sweptProfile(f, thickness);
    return { ...common, shape: 'heightfield', center: [center[0], center[1], center[2] + midZ], grid };
  });
  const surfaces = new Set(statics.flatMap((s) => (s.surface ? [s.surface] : [])));
  if (surfaces.size > MAX_SURFACES) root.get('statics').fail(`at most ${MAX_SURFACES} surface names, got ${surfaces.size}`);

  const contactMaterials = (root.opt('contactMaterials')?.array(0, 64) ?? []).map((f): ContactMaterialDef => {
    f.object(['material', 'surface', 'friction', 'axis', 'softErp', 'softCfm']);
    const surface = f.get('surface').string(40);
    if (!surfaces.has(surface)) f.get('surface').fail(`no static has surface "${surface}" (surfaces: ${[...surfaces].join(', ') || 'none'})`);
    const fr = f.get('friction');
    let along: number, across: number;
    if (fr.isNumber()) along = across = fr.number(0, 10);
    else {
      fr.object(['along', 'across']);
      along = fr.get('along').number(0, 10);
      across = fr.get('across').number(0, 10);
    }
    const axis = (f.opt('axis')?.vec(3) ?? [0, 0, 1]) as [number, number, number];
    if (Math.abs(Math.hypot(...axis) - 1) > 1e-6) f.get('axis').fail('must be a unit vector');
    return {
      material: f.get('material').string(40),
      surface,
      along,
      across,
      axis,
      softErp: f.opt('softErp')?.number(0, 1) ?? physics.contactErp,
      softCfm: f.opt('softCfm')?.number(0, 1) ?? physics.contactCfm,
    };
  });
  const pairs = new Set<string>();
  contactMaterials.forEach((m, i) => {
    const key = `${m.material}|${m.surface}`;
    if (pairs.has(key)) root.get('contactMaterials').array()[i].fail(`a second row for material "${m.material}" on surface "${m.surface}"`);
    pairs.add(key);
  });

  const scenery = (root.opt('scenery')?.array(0, 64) ?? []).map((f): SceneryDef => {
    f.object(['name', 'size', 'center', 'color', 'opacity']);
    const size = f.get('size').vec(3) as [number, number, number];
    if (size.some((s) => !(s > 0))) f.get('size').fail('box sides must be positive');
    return {
      name: f.get('name').string(),
      size,
      center: f.get('center').vec(3) as [number, number, number],
      color: color(f.opt('color'), '#c8c8c8'),
      opacity: f.opt('opacity')?.number(0, 1) ?? 1,
    };
  });

  let water: WaterDef | undefined;
  const wf = root.opt('water');
  if (wf) {
    wf.object(['surfaceY', 'density', 'dragScale', 'angularDamping', 'bodyAxis', 'upperBody', 'outward', 'color']);
    const outward = wf.get('outward').vec(3) as [number, number, number];
    if (outward[1] !== 0 || Math.abs(Math.hypot(...outward) - 1) > 1e-9) wf.get('outward').fail('must be a horizontal unit vector');
    const ax = wf.get('bodyAxis').object(['from', 'to']);
    water = {
      surfaceY: wf.get('surfaceY').number(),
      density: wf.get('density').number(100, 2000),
      dragScale: wf.get('dragScale').number(0, 10),
      angularDamping: wf.get('angularDamping').number(0, 100),
      axisFrom: ax.get('from').array(2, 2).map((f) => f.string()) as [string, string],
      axisTo: ax.get('to').string(),
      upperBody: wf.get('upperBody').array(1).map((f) => f.string()),
      outward,
      color: color(wf.opt('color'), '#2f7fb8'),
    };
  }
  const tf = root.opt('touchdown')?.object(['bodyAxis', 'landing', 'minAir', 'window']);
  const tax = tf?.get('bodyAxis').object(['from', 'to']);
  const touchdown = tf && tax && {
    axisFrom: tax.get('from').array(2, 2).map((f) => f.string()) as [string, string],
    axisTo: tax.get('to').string(),
    landing: tf.get('landing').array(1, 8).map((f) => f.string()),
    minAir: tf.opt('minAir')?.number(0, 10) ?? 0.5,
    window: tf.opt('window')?.number(0, 10) ?? 1,
  };
  const ref = root.opt('runEnd')?.object(['after', 'delay']);
  const runEnd = ref && { after: ref.get('after').oneOf(['submerged', 'landed'] as const), delay: ref.opt('delay')?.number(0, 60) ?? 0 };
  if (runEnd?.after === 'submerged' && !root.has('water')) ref!.get('after').fail('"submerged" needs the scene\'s water');
  if (runEnd?.after === 'landed' && !root.has('touchdown')) ref!.get('after').fail('"landed" needs the scene\'s touchdown sensor');
  const sf = root.opt('stabilizer')?.object(['body', 'kp', 'kd', 'maxTorque']);
  const stabilizer = sf && { body: sf.get('body').string(), kp: sf.get('kp').number(0, 1e5), kd: sf.get('kd').number(0, 1e4), maxTorque: sf.get('maxTorque').number(0.001, 1e5) };
  const af = root.opt('air')?.object(['density', 'wind']);
  const air = af && { density: af.get('density').number(0.01, 5), wind: (af.opt('wind')?.vec(3) ?? [0, 0, 0]) as [number, number, number] };
  const cf = root.get('camera').object(['follow', 'offset']);
  return {
    id: root.get('id').string(),
    name: root.get('name').string(),
    // The sport module of this id judges the scene (web/src/sports/index.ts); without one, nothing does.
    sport: root.get('sport').string(40),
    character: root.get('character').string(),
    palette: root.get('palette').string(),
    physics,
    duration: root.get('duration').number(0.1, 120),
    placements,
    defaultPlacement,
    statics,
    contactMaterials,
    scenery,
    water,
    touchdown,
    stabilizer,
    runEnd,
    air,
    camera: { follow: cf.get('follow').string(), offset: cf.get('offset').vec(3) as [number, number, number] },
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
  if (scene.stabilizer) need(scene.stabilizer.body, 'stabilizer.body');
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
