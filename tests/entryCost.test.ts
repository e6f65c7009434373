// The entry cost (paper section 3.4) recomputed here from the simulated states, step by step, over
// the exact window: from the first step a segment's shape is below the water surface to the step
// the whole upper body (head, torso, arms) is under it. It must match what the core integrates.
import { describe, expect, it } from 'vitest';
import { angleBetween, rotate, type V3 } from '../web/src/analysis/geometry';
import type { CharacterDef } from '../web/src/model/character';
import { STATE_DOUBLES_PER_BODY } from '../web/src/sim/abi';
import { MotionPlayer } from '../web/src/sim/MotionPlayer';
import { durationSteps } from '../web/src/sim/runMotion';
import { loadMotion, newCore, PRESET_DIVE } from './helpers';

/** Lowest and highest world y of a body's collision shape. */
function extent(c: CharacterDef, state: Float64Array, i: number): [number, number] {
  const o = i * STATE_DOUBLES_PER_BODY, y = state[o + 1], s = c.bodies[i].shape;
  let h: number;
  if (s.type === 'sphere') h = s.radius;
  else if (s.type === 'capsule') h = Math.abs(rotate(state, o + 3, [0, 1, 0])[1]) * s.length / 2 + s.radius;
  else {
    const axes: V3[] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
    h = axes.reduce((sum, a, k) => sum + Math.abs(rotate(state, o + 3, a)[1]) * s.size[k] / 2, 0);
  }
  return [y - h, y + h];
}

describe('the entry cost', () => {
  it('is the body axis\' angle from head-down vertical, integrated over the exact window', async () => {
    const core = await newCore();
    const { character: c, scene } = core.bundle;
    const water = scene.water!;
    const motion = loadMotion(PRESET_DIVE);
    const player = new MotionPlayer(core);
    player.start(motion.events);
    const state = new Float64Array(core.bodyCount * STATE_DOUBLES_PER_BODY);
    const idx = (n: string) => c.bodyIndex(n);
    const upper = water.upperBody.map(idx);
    let firstTouch = -1, submerged = -1, cost = 0;
    const total = durationSteps(core, motion);
    while (!player.finished(total) && submerged < 0) {
      player.advance(1);
      core.readState(state);
      const k = core.stepCount;
      if (firstTouch < 0 && c.bodies.some((_, i) => extent(c, state, i)[0] < water.surfaceY)) firstTouch = k;
      if (firstTouch < 0) continue;
      const p = (i: number): V3 => [state[i * 13], state[i * 13 + 1], state[i * 13 + 2]];
      const [fa, fb] = water.axisFrom.map(idx), head = idx(water.axisTo);
      const feet: V3 = [(p(fa)[0] + p(fb)[0]) / 2, (p(fa)[1] + p(fb)[1]) / 2, (p(fa)[2] + p(fb)[2]) / 2];
      const axis: V3 = [p(head)[0] - feet[0], p(head)[1] - feet[1], p(head)[2] - feet[2]];
      cost += angleBetween(axis, [0, -1, 0]) * core.dt;
      if (upper.every((i) => extent(c, state, i)[1] <= water.surfaceY)) submerged = k;
    }
    expect(firstTouch).toBeGreaterThan(0);
    expect(submerged).toBeGreaterThan(firstTouch);
    const m = core.entryMetrics();
    expect(m.firstTouch).toBeCloseTo(firstTouch * core.dt, 9);
    expect(m.submerged).toBeCloseTo(submerged * core.dt, 9);
    expect(m.cost).toBeGreaterThan(0);
    expect(Math.abs(m.cost - cost) / cost).toBeLessThan(1e-9);
  });
});
