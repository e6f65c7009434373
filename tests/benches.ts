// Small test benches built from model JSON through the real parsers: a rig of two bodies and a
// joint, and the scene and palette around it, for checking one mechanism of the core at a time
// against a computation done here.
import { parseCharacter } from '../web/src/model/character';
import type { SceneBundle } from '../web/src/model/bundle';
import { parsePalette } from '../web/src/model/palette';
import { parseScene } from '../web/src/model/scene';

type Json = Record<string, unknown>;

export interface BenchOptions {
  bodies: Json[];
  joints: Json[];
  statics?: Json[];
  gravity?: number;
  maxSpeed?: number;
  extra?: Json;
  /** Extra scene fields (contactMaterials...). */
  sceneExtra?: Json;
  /** Extra palette fields (channels...). */
  paletteExtra?: Json;
}

export function bench(o: BenchOptions): SceneBundle {
  const character = parseCharacter('bench character', JSON.stringify({
    format: 'airtime-character', version: 1, name: 'bench', bodies: o.bodies, joints: o.joints, ...(o.extra ?? {}),
  }));
  const scene = parseScene('bench scene', JSON.stringify({
    format: 'airtime-scene', version: 1, id: 'bench', name: 'bench', sport: 'diving', character: 'bench', palette: 'bench',
    physics: { dt: 0.002, gravity: o.gravity ?? 0, contactErp: 0.2, contactCfm: 1e-5, jointErp: 0.6, maxSpeed: o.maxSpeed ?? 60, solverIterations: 20 },
    duration: 5, placements: { start: { position: [0, 0, 0], yaw: 0 } }, defaultPlacement: 'start',
    statics: o.statics ?? [], camera: { follow: (o.bodies[0] as { name: string }).name, offset: [3, 1, 0] },
    ...(o.sceneExtra ?? {}),
  }));
  const palette = parsePalette('bench palette', JSON.stringify({
    format: 'airtime-palette', version: 1, id: 'bench', sport: 'diving', columns: 1,
    actions: [{ id: 'hold', label: 'hold', duration: 0, x: { label: '-' }, y: { label: '-' } }],
    ...(o.paletteExtra ?? {}),
  }), character);
  return { scene, character, palette };
}

export const sphere = (name: string, mass: number, inertia: number, com: number[], collides = false): Json => ({
  name, mass, inertia: [inertia, inertia, inertia], com, shape: { type: 'sphere', radius: 0.05 }, collides,
});
