// Scene files (public/models/scenes/*.json): the physics settings, the static surroundings the
// character touches, optional water, where the character starts, and what only the eye sees.
import type { CharacterDef } from './character';
import { Field, ModelError, parseJson } from './check';

export type StaticDef =
  | { name: string; shape: 'box'; size: [number, number, number]; center: [number, number, number]; friction: number; color: string }
  | { name: string; shape: 'plane'; normal: [number, number, number]; offset: number; friction: number; color: string };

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
  /** Simulated seconds kept after the cost window closes, so the entry can be watched. */
  stopAfterSubmerged: number;
  /** Horizontal unit vector from the platform toward the water (the dive judge's "facing the water"). */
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
  scenery: SceneryDef[];
  water?: WaterDef;
  camera: { follow: string; offset: [number, number, number] };
}

const DEG = Math.PI / 180;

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
    'placements', 'defaultPlacement', 'statics', 'scenery', 'water', 'camera',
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
    const p = plf.get(key).object(['position', 'yaw']);
    placements[key] = { position: p.get('position').vec(3) as [number, number, number], yaw: p.get('yaw').number(-360, 360) * DEG };
  }
  if (Object.keys(placements).length === 0) plf.fail('needs at least one placement');
  const defaultPlacement = root.get('defaultPlacement').string();
  if (!placements[defaultPlacement]) root.get('defaultPlacement').fail(`no placement named "${defaultPlacement}"`);

  const statics = root.get('statics').array(0, 32).map((f): StaticDef => {
    f.object(['name', 'shape', 'size', 'center', 'normal', 'offset', 'friction', 'color']);
    const shape = f.get('shape').oneOf(['box', 'plane'] as const);
    const name = f.get('name').string();
    const friction = f.get('friction').number(0, 10);
    const c = color(f.opt('color'), '#9aa4ad');
    if (shape === 'box') {
      const size = f.get('size').vec(3) as [number, number, number];
      if (size.some((s) => !(s > 0))) f.get('size').fail('box sides must be positive');
      return { name, shape, size, center: f.get('center').vec(3) as [number, number, number], friction, color: c };
    }
    const normal = f.get('normal').vec(3) as [number, number, number];
    const len = Math.hypot(...normal);
    if (Math.abs(len - 1) > 1e-6) f.get('normal').fail('must be a unit vector');
    return { name, shape, normal, offset: f.get('offset').number(), friction, color: c };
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
    wf.object(['surfaceY', 'density', 'dragScale', 'angularDamping', 'bodyAxis', 'upperBody', 'stopAfterSubmerged', 'outward', 'color']);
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
      stopAfterSubmerged: wf.get('stopAfterSubmerged').number(0, 10),
      outward,
      color: color(wf.opt('color'), '#2f7fb8'),
    };
  }
  const cf = root.get('camera').object(['follow', 'offset']);
  return {
    id: root.get('id').string(),
    name: root.get('name').string(),
    sport: root.get('sport').oneOf(['diving', 'aerials', 'halfpipe', 'snowboard'] as const),
    character: root.get('character').string(),
    palette: root.get('palette').string(),
    physics,
    duration: root.get('duration').number(0.1, 120),
    placements,
    defaultPlacement,
    statics,
    scenery,
    water,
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
  if (scene.water) {
    scene.water.axisFrom.forEach((n) => need(n, 'water.bodyAxis.from'));
    need(scene.water.axisTo, 'water.bodyAxis.to');
    scene.water.upperBody.forEach((n) => need(n, 'water.upperBody'));
  }
}
