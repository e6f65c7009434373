// Shared fixtures for the Vitest suites: the real .wasm module and real model files.
import { readFileSync } from 'node:fs';
import { loadSceneBundle, type SceneBundle } from '../web/src/model/bundle';
import { parseMotion, type Motion } from '../web/src/model/motion';
import { MODELS_DIR, nodeReader } from '../web/src/model/nodeReader';
import { loadModuleNode } from '../web/src/sim/loadModuleNode';
import { SimCore } from '../web/src/sim/SimCore';

export const PRESET_DIVE = 'motions/dive-101b.json';

export function readModel(path: string): string {
  return readFileSync(MODELS_DIR + path, 'utf8');
}

export function loadMotion(path: string): Motion {
  return parseMotion(path, readModel(path));
}

export async function platformBundle(): Promise<SceneBundle> {
  return loadSceneBundle(nodeReader, 'platform-5m');
}

/** A fresh module instance (its own heap) with the bundle built into it. */
export async function newCore(bundle?: SceneBundle): Promise<SimCore> {
  return new SimCore(await loadModuleNode(), bundle ?? (await platformBundle()));
}

export const RAD = Math.PI / 180;
