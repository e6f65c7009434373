// Several events optimized at once (sim/optimizeEvents.ts) by the simplex method (sim/nelderMead.ts):
// the method finds a known minimum, and on 101B it lowers the entry cost by moving the take-off,
// pike and extension, keeping every press a user could have made.
import { describe, expect, it } from 'vitest';
import { nelderMead } from '../web/src/sim/nelderMead';
import { optimizeEvents } from '../web/src/sim/optimizeEvents';
import { durationSteps, runMotion } from '../web/src/sim/runMotion';
import { timingCostOf } from '../web/src/sports';
import { loadMotion, newCore } from './helpers';

describe('optimizing several events at once', () => {
  it('the simplex method finds the minimum of Rosenbrock\'s valley from (-1.2, 1)', () => {
    let calls = 0;
    const r = nelderMead(([x, y]) => (calls++, (1 - x) ** 2 + 100 * (y - x * x) ** 2), [-1.2, 1], { iterations: 2000, step: 0.5, tolerance: 1e-14 });
    expect(r.x[0]).toBeCloseTo(1, 3);
    expect(r.x[1]).toBeCloseTo(1, 3);
    expect(calls).toBeLessThan(1000);
  });

  it('lowers 101B\'s entry cost by moving its take-off, pike and extension together', async () => {
    const core = await newCore();
    const motion = loadMotion('motions/dive-101b.json');
    const r = optimizeEvents(core, motion.events, [2, 3, 4], { step: 0 }, durationSteps(core, motion), timingCostOf, { iterations: 30 });
    expect(r.previous).not.toBeNull();
    expect(r.cost!).toBeLessThan(r.previous!);
    // Still a take a user could press: in order, on the step grid, within 0.3 s, x and y in [0, 1].
    r.events.forEach((e, i) => {
      if (i > 0) expect(e.t).toBeGreaterThanOrEqual(r.events[i - 1].t);
      expect(Math.abs(e.t - motion.events[i].t)).toBeLessThanOrEqual(0.3 + 1e-9);
      expect(Math.abs(e.t / core.dt - Math.round(e.t / core.dt))).toBeLessThan(1e-6);
      for (const v of [e.x, e.y]) expect(v >= 0 && v <= 1).toBe(true);
    });
    expect(r.events.slice(0, 2)).toEqual(motion.events.slice(0, 2));
    // The cost it reports is the run's: simulated again from the file, the same.
    expect(runMotion(core, { ...motion, events: r.events }).entry!.cost).toBeCloseTo(r.cost!, 9);
  }, 60_000);
});
