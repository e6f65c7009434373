// The step's profile (sim_set_profile, what `airtime bench` reports per phase and part): it only
// reads a clock, so a profiled run, with the solver split or not, ends on the plain run's hash; and
// it counts 101B's steps on the platform, in the air and in the water where the dive has them.
import { describe, expect, it } from 'vitest';
import { PROFILE } from '../web/src/sim/abi';
import { runMotion } from '../web/src/sim/runMotion';
import { loadMotion, newCore } from './helpers';

describe('the step profile', async () => {
  const core = await newCore();
  const motion = loadMotion('motions/dive-101b.json');
  const plain = runMotion(core, motion, { trajectory: true });

  for (const split of [false, true])
    it(`changes nothing${split ? ' with the solver split' : ''}, and parts the dive into its phases`, () => {
      core.setProfile(true, split);
      const profiled = runMotion(core, motion);
      const phases = core.profile();
      core.setProfile(false);
      expect(profiled.stateHash).toBe(plain.stateHash);
      const [touching, air, water] = phases;
      expect(touching[PROFILE.steps] + air[PROFILE.steps] + water[PROFILE.steps]).toBe(plain.steps);
      // 101B: about 1.6 s on the platform, 1.1 s in the air, and the rest in the water.
      const steps = (s: number) => s * core.dt;
      expect(steps(touching[PROFILE.steps])).toBeGreaterThan(1.4);
      expect(steps(air[PROFILE.steps])).toBeGreaterThan(0.9);
      expect(steps(water[PROFILE.steps])).toBeGreaterThan(0.2);
      // Every step solves, and the air has no contacts to make but still collides (broad phase).
      for (const p of phases) expect(p[PROFILE.iterations]).toBeGreaterThan(0);
      expect(touching[PROFILE.rows] > 0).toBe(split);
      expect(air[PROFILE.media]).toBeGreaterThan(0);
    });
});
