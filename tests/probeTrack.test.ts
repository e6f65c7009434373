// The core's probe and the track the overlays and the plot panel read (analysis/probeTrack.ts), on
// real takes: probing changes nothing, the contact forces obey the impulse-momentum law on the
// platform, the centre of pressure lies under the feet, the somersault and twist agree with the
// judge's, and on the snow the edge angle and the stabilizer's force are recorded.
import { describe, expect, it } from 'vitest';
import { NET_FLOATS, probeSampleAt, probeTrack, trunkOf } from '../web/src/analysis/probeTrack';
import { overlayTrack } from '../web/src/analysis/overlays';
import { loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { durationSteps, runMotion } from '../web/src/sim/runMotion';
import { Take } from '../web/src/sim/Take';
import { judgeRun } from '../web/src/sports';
import type { DiveVerdict } from '../web/src/sports/diving/diveJudge';
import { loadMotion, newCore, platformBundle } from './helpers';

describe('the probe on a dive (101B)', async () => {
  const bundle = await platformBundle();
  const core = await newCore(bundle);
  const motion = loadMotion('motions/dive-101b.json');
  const torso = trunkOf(bundle.character);
  const plain = runMotion(core, motion, { trajectory: true });
  const verdict = judgeRun(bundle, plain) as DiveVerdict;
  const track = probeTrack(core, motion, torso, (c) => c.entryCost);
  const take = new Take(core, durationSteps(core, motion));
  take.simulate(motion.events);
  const flight = overlayTrack(bundle, take.record()).flights[0];
  const mass = bundle.character.bodies.reduce((m, b) => m + b.mass, 0);

  it('changes nothing: the probed run ends in the same state as the plain one', () => {
    expect(track.stateHash).toBe(plain.stateHash);
    expect(track.samples).toBe(Math.floor(plain.steps / 5) + 1);
  });

  it('records contacts on the platform and none in the air', () => {
    const on = probeSampleAt(track, 0.5), air = probeSampleAt(track, (flight.start + flight.end) / 2);
    expect(track.contactCount[on]).toBeGreaterThan(0);
    expect(track.contactCount[air]).toBe(0);
    for (let j = probeSampleAt(track, flight.start + 0.02); j < probeSampleAt(track, flight.end - 0.02); j++) expect(track.contactCount[j]).toBe(0);
  });

  it('gives contact forces whose impulse is the change of momentum from the stance to the take-off', () => {
    // From rest to the take-off: the platform's impulse is m Δv plus gravity's share, m g T.
    const last = probeSampleAt(track, flight.start);
    let iy = 0, iz = 0;
    for (let j = 1; j <= last; j++) {
      iy += track.net[j * NET_FLOATS + 1] * track.every;
      iz += track.net[j * NET_FLOATS + 2] * track.every;
    }
    const g = -bundle.scene.physics.gravity, T = last * track.every;
    expect(iy).toBeGreaterThan(0.97 * mass * (flight.v[1] + g * T));
    expect(iy).toBeLessThan(1.03 * mass * (flight.v[1] + g * T));
    expect(Math.abs(iz - mass * flight.v[2])).toBeLessThan(0.05 * mass * Math.abs(flight.v[2]) + 2);
  });

  it('puts the centre of pressure under the feet and the balance target near it while standing', () => {
    for (const t of [0.3, 0.8, 1.2]) {
      const j = probeSampleAt(track, t), n = track.net.subarray(j * NET_FLOATS, j * NET_FLOATS + 6);
      const b = track.balance.subarray(j * 10, j * 10 + 10);
      expect(b[0]).toBe(1);
      // The platform's top is at the feet's soles: the pressure acts there, within a foot of the support.
      expect(Math.hypot(n[3] - b[4], n[5] - b[6])).toBeLessThan(0.2);
      expect(Math.hypot(b[7] - b[4], b[9] - b[6])).toBeLessThan(0.2);
    }
  });

  it('turns the somersault the judge counts, from take-off to the water', () => {
    const a = probeSampleAt(track, verdict.takeoffTime), e = probeSampleAt(track, plain.entry!.firstTouch!);
    expect(Math.abs(track.somersault[e] - track.somersault[a] - verdict.rotationDeg)).toBeLessThan(15);
    expect(Math.abs(track.twist[e] - track.twist[a])).toBeLessThan(20);
  });

  it('plots the sport cost from the water on and every dof against its target', () => {
    const e = probeSampleAt(track, plain.entry!.firstTouch!);
    expect(track.cost[e - 5]).toBe(0);
    expect(track.cost[track.samples - 1]).toBeCloseTo(plain.entry!.cost, 5);
    // The targets move with the events; the angles follow them.
    const dof = 0;
    const series = (a: Float32Array) => Array.from({ length: track.samples }, (_, j) => a[j * track.dofs + dof]);
    expect(new Set(series(track.dofTargets)).size).toBeGreaterThan(2);
  });
});

describe('the probe on a twisting dive (5132D)', async () => {
  const bundle = await platformBundle();
  const core = await newCore(bundle);
  const motion = loadMotion('motions/dive-5132d.json');
  const plain = runMotion(core, motion, { trajectory: true });
  const verdict = judgeRun(bundle, plain) as DiveVerdict;
  const track = probeTrack(core, motion, trunkOf(bundle.character));

  it('turns the twist the judge counts', () => {
    const a = probeSampleAt(track, verdict.takeoffTime), e = probeSampleAt(track, plain.entry!.firstTouch!);
    expect(Math.abs(Math.abs(track.twist[e] - track.twist[a]) - Math.abs(verdict.twistDeg))).toBeLessThan(25);
    // A full twist (two halves): at least three quarters of it.
    expect(Math.abs(track.twist[e] - track.twist[a])).toBeGreaterThan(270);
  });
});

describe('the probe on the snow (the drop-off ride)', async () => {
  const bundle = await loadSceneBundle(nodeReader, 'ride-dropoff');
  const core = await newCore(bundle);
  const motion = loadMotion('motions/ride-dropoff.json');
  const track = probeTrack(core, motion, trunkOf(bundle.character));
  const stabilizer = bundle.scene.stabilizer!;
  if (stabilizer.kind !== 'lean') throw new Error('the ride has the lean stabilizer');
  const bound = stabilizer.maxForce;

  it('records the board on its edges and the stabilizer within its bound', () => {
    let maxEdge = 0, active = 0, maxForce = 0;
    for (let j = 0; j < track.samples; j++) {
      if (!Number.isNaN(track.edgeDeg[j])) maxEdge = Math.max(maxEdge, Math.abs(track.edgeDeg[j]));
      if (track.stabilizer[j * 4] === 1) {
        active++;
        maxForce = Math.max(maxForce, Math.hypot(track.stabilizer[j * 4 + 1], track.stabilizer[j * 4 + 2], track.stabilizer[j * 4 + 3]));
      }
    }
    expect(maxEdge).toBeGreaterThan(20);
    expect(active).toBeGreaterThan(track.samples / 4);
    expect(maxForce).toBeGreaterThan(0);
    expect(maxForce).toBeLessThanOrEqual(bound * 1.0001);
  });
});
