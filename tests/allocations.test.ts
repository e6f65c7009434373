// Nothing allocates per step (the brief; issue 13's memory lever): the core's heap allocations,
// counted by the link's wrap of malloc and realloc (sim_allocation_count), over each scene's bench
// motion. The first runs may grow ODE's scratch buffers to the run's needs (a height field's zones,
// the step's arena); after that a whole run allocates nothing. ODE's height-field collider had
// allocated 0.64 times a step on the aerials site, every run alike (a temporary ray geom, scratch
// buffers reallocated back and forth); wasm/build.sh patches it (the contacts the same bit for bit).
import { describe, expect, it } from 'vitest';
import { loadIndex, loadSceneBundle } from '../web/src/model/bundle';
import { parseMotion } from '../web/src/model/motion';
import { nodeReader } from '../web/src/model/nodeReader';
import { loadModuleNode } from '../web/src/sim/loadModuleNode';
import { runMotion } from '../web/src/sim/runMotion';
import { SimCore } from '../web/src/sim/SimCore';

describe('heap allocations in the step', async () => {
  const index = await loadIndex(nodeReader);
  for (const scene of index.scenes.filter((s) => s.bench)) {
    it(`${scene.id}: a handful while the buffers grow in the first run, then none in a whole run`, async () => {
      const core = new SimCore(await loadModuleNode(), await loadSceneBundle(nodeReader, scene.id, index));
      const motion = parseMotion(scene.bench!.motion, await nodeReader(scene.bench!.motion));
      const counts: number[] = [];
      let steps = 0, hash = '';
      for (let run = 0; run < 3; run++) {
        const before = core.allocationCount();
        const r = runMotion(core, motion);
        counts.push(core.allocationCount() - before);
        if (run > 0) expect(r.stateHash).toBe(hash);
        [steps, hash] = [r.steps, r.stateHash];
      }
      expect(steps).toBeGreaterThan(1000);
      expect(counts[0] / steps).toBeLessThan(0.05);
      expect(counts[2]).toBe(0);
    }, 60_000);
  }
});
