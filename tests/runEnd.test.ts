// Where a run ends is decided inside the core's step (the scene's runEnd): 0.4 s after a dive's
// upper body is under water, a second after a jump's landing window closes. The core stops on that
// very step whatever chunks the caller steps in, and takes no step after it.
import { describe, expect, it } from 'vitest';
import { loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { STATUS } from '../web/src/sim/abi';
import { MotionPlayer } from '../web/src/sim/MotionPlayer';
import { runMotion } from '../web/src/sim/runMotion';
import { loadMotion, newCore, platformBundle, PRESET_DIVE } from './helpers';

describe('the run end', () => {
  it('comes 0.4 s after a dive\'s upper body is under water, on the same step in any chunks', async () => {
    const bundle = await platformBundle();
    const core = await newCore(bundle);
    const motion = loadMotion(PRESET_DIVE);
    const ends: number[] = [];
    for (const chunk of [1, 7, 100000]) {
      const player = new MotionPlayer(core);
      player.start(motion.events);
      while (!player.finished(100000)) player.advanceRun(chunk, 100000);
      expect(core.status).toBe(STATUS.runEnded);
      const submerged = core.submergedTime;
      expect(core.stepCount).toBe(Math.round(submerged / core.dt) + Math.round(0.4 / core.dt));
      ends.push(core.stepCount);
      expect(core.step(10)).toBe(STATUS.runEnded); // no step after the end
      expect(core.stepCount).toBe(ends.at(-1));
    }
    expect(new Set(ends).size).toBe(1);
    expect(runMotion(core, motion).steps).toBe(ends[0]);
  });

  it('comes a set delay after a jump\'s landing window closes', async () => {
    const base = await loadSceneBundle(nodeReader, 'aerials-site');
    const bundle = { ...base, scene: { ...base.scene, runEnd: { after: 'landed' as const, delay: 0.25 } } };
    const core = await newCore(bundle);
    const motion = { ...loadMotion('motions/aerial-bL.json'), duration: 20 };
    const result = runMotion(core, motion);
    const t = core.touchdown()!;
    expect(t.windowClosed).toBe(true);
    expect(result.steps).toBe(Math.round((t.time + 1) / core.dt) + Math.round(0.25 / core.dt));
    expect(result.steps).toBeLessThan(Math.round(20 / core.dt));
  });
});
