// Every preset's final state hash, as recorded in presetHashes.json: the step's results are pinned
// to the bit, so a change meant only to make the step faster (a build flag, a patch of ODE's solver)
// fails here if it moves one bit of one preset. A change meant to alter the physics rewrites the
// record once (each preset's `npx airtime sim` stateHash), and its commit says why they moved.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { loadIndex, loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { runMotion } from '../web/src/sim/runMotion';
import type { SimCore } from '../web/src/sim/SimCore';
import { loadMotion, newCore } from './helpers';

const recorded: Record<string, string> = JSON.parse(readFileSync(new URL('./presetHashes.json', import.meta.url), 'utf8'));

describe('every preset, simulated in Node on the real .wasm', async () => {
  const index = await loadIndex(nodeReader);

  it('has a recorded hash, and every recorded hash is a preset', () => {
    expect(Object.keys(recorded).sort()).toEqual(index.motions.map((m) => m.file).sort());
  });

  const cores = new Map<string, SimCore>();
  for (const preset of index.motions) {
    it(`${preset.file} ends on its recorded state hash`, async () => {
      const motion = loadMotion(preset.file);
      if (!cores.has(motion.scene)) cores.set(motion.scene, await newCore(await loadSceneBundle(nodeReader, motion.scene)));
      expect(runMotion(cores.get(motion.scene)!, motion).stateHash).toBe(recorded[preset.file]);
    });
  }
});
