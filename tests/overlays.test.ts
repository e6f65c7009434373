// What the physics overlays draw (analysis/overlays.ts), from a real take: the flight from take-off
// to the water, its ballistic parabola against the centre of mass's path, and the angular momentum
// (from the recorded poses) against the one the trajectory's own velocities give.
import { describe, expect, it } from 'vitest';
import { momentumOf } from '../web/src/analysis/flightAudit';
import { overlayTrack } from '../web/src/analysis/overlays';
import { durationSteps, runMotion } from '../web/src/sim/runMotion';
import { Take } from '../web/src/sim/Take';
import { loadMotion, newCore, platformBundle } from './helpers';

describe('the physics overlays', async () => {
  const bundle = await platformBundle();
  const core = await newCore(bundle);
  const motion = loadMotion('motions/dive-101b.json');
  const take = new Take(core, durationSteps(core, motion));
  take.simulate(motion.events);
  const track = overlayTrack(bundle, take.record());
  const run = runMotion(core, motion, { trajectory: true });

  it('finds the one flight, from the platform to the water', () => {
    expect(track.flights).toHaveLength(1);
    const f = track.flights[0];
    expect(f.start).toBeGreaterThan(1.4);
    expect(f.start).toBeLessThan(2);
    // Until the hands touch the water.
    expect(f.end).toBeGreaterThan(2.5);
    expect(f.end).toBeLessThan(2.8);
    expect(f.v[1]).toBeGreaterThan(0.3); // a jump: rising at take-off
  });

  it('draws a parabola that the centre of mass follows through the air (drag aside)', () => {
    const f = track.flights[0];
    for (const after of [0.3, 0.6, 0.9]) {
      const j = Math.round((f.start + after) / track.every);
      const tau = j * track.every - f.start; // the sample's own time
      const at = [track.com[3 * j], track.com[3 * j + 1], track.com[3 * j + 2]];
      const ballistic = [f.p[0] + f.v[0] * tau, f.p[1] + f.v[1] * tau + 0.5 * track.gravity * tau * tau, f.p[2] + f.v[2] * tau];
      const off = Math.hypot(at[0] - ballistic[0], at[1] - ballistic[1], at[2] - ballistic[2]);
      expect(off).toBeLessThan(0.005);
    }
  });

  it('gives the angular momentum the trajectory\'s own velocities give, about the somersault axis', () => {
    const f = track.flights[0];
    for (const tau of [0.2, 0.5, 0.8]) {
      const t = f.start + tau;
      const j = Math.round(t / track.every);
      const L = [track.momentum[3 * j], track.momentum[3 * j + 1], track.momentum[3 * j + 2]];
      const frame = run.trajectory!.find((fr) => Math.abs(fr.t - j * track.every) < 1e-6)!;
      const exact = momentumOf(bundle.character, frame.bodies.flat()).L;
      const size = Math.hypot(...exact);
      expect(size).toBeGreaterThan(10);
      expect(Math.hypot(L[0] - exact[0], L[1] - exact[1], L[2] - exact[2])).toBeLessThan(0.03 * size);
      // A forward somersault: about the lateral (x) axis.
      expect(Math.abs(L[0])).toBeGreaterThan(0.95 * Math.hypot(...L));
    }
  });

  it('keeps poses every 50 ms for onion skins', () => {
    const n = bundle.character.bodies.length;
    expect(track.poses.length).toBe((Math.floor(take.length / 25) + 1) * n * 7);
    // The pose at 1 s is the take's frame at step 500.
    const j = Math.round(1 / track.poseEvery);
    const frame = take.record().pose(500);
    expect(track.poses[(j * n) * 7 + 1]).toBeCloseTo(frame[1], 6);
  });
});
