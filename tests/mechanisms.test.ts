// The core's mechanisms one at a time, each on a bench of its own and checked against a computation
// made here: a PD servo's step response against the second-order system its gains and inertia
// define, a hinge stop holding a load with its servo off, and both ways a run is stopped as blown up.
import { describe, expect, it } from 'vitest';
import type { ResolvedAction } from '../web/src/model/palette';
import { STATUS } from '../web/src/sim/abi';
import { bench, sphere } from './benches';
import { newCore, platformBundle, RAD } from './helpers';

function target(dofs: number, values: Record<number, number>, duration = 0): ResolvedAction {
  const targets = new Float64Array(dofs).fill(NaN);
  for (const [k, v] of Object.entries(values)) targets[Number(k)] = v;
  return { duration, targets };
}

/** I th'' + kd th' + kp (th - goal) = 0 from rest at 0 (underdamped). */
function secondOrder(kp: number, kd: number, inertia: number, goal: number, t: number): number {
  const wn = Math.sqrt(kp / inertia), zeta = kd / (2 * Math.sqrt(kp * inertia));
  const wd = wn * Math.sqrt(1 - zeta * zeta);
  return goal * (1 - Math.exp(-zeta * wn * t) * (Math.cos(wd * t) + (zeta / Math.sqrt(1 - zeta * zeta)) * Math.sin(wd * t)));
}

describe('a PD servo', () => {
  // A light link on a hinge at its centre of mass, on a base 10^4 times heavier: the link turns
  // about the hinge with its own inertia. Gains for a 10 rad/s natural frequency, damping ratio 0.2.
  const inertia = 0.1, kp = 10, kd = 0.4;
  const rig = (gains: { kp: number; kd: number }) => bench({
    bodies: [sphere('base', 1e4, 1e3, [0, 0, 0]), sphere('link', 1, inertia, [0, 0, 0])],
    joints: [{ name: 'hinge', type: 'hinge', parent: 'base', child: 'link', anchor: [0, 0, 0], torqueLimit: 1e6,
      dofs: [{ name: 'turn', axis: [1, 0, 0], range: [-180, 180], ...gains }] }],
  });

  it('follows the second-order step response its kp, kd and the inertia give', async () => {
    const core = await newCore(rig({ kp, kd }));
    const goal = 40 * RAD;
    core.apply(target(1, { 0: goal }));
    const angle = new Float64Array(1);
    let worst = 0;
    for (let k = 1; k <= 750; k++) {
      core.step(1);
      core.readDofs(angle);
      worst = Math.max(worst, Math.abs(angle[0] - secondOrder(kp, kd, inertia, goal, k * core.dt)));
    }
    // Within 2 % of the step over 1.5 s: a 20 % weaker spring is off by more than 10 times that.
    expect(worst / goal).toBeLessThan(0.02);
    const weaker = Math.max(...Array.from({ length: 750 }, (_, k) => Math.abs(secondOrder(0.8 * kp, kd, inertia, goal, (k + 1) * core.dt) - secondOrder(kp, kd, inertia, goal, (k + 1) * core.dt))));
    expect(weaker / goal).toBeGreaterThan(0.2);
  });

  it('overshoots as much as its damping ratio says', async () => {
    const core = await newCore(rig({ kp, kd }));
    const goal = 20 * RAD;
    core.apply(target(1, { 0: goal }));
    const angle = new Float64Array(1);
    let peak = 0;
    for (let k = 0; k < 500; k++) {
      core.step(1);
      core.readDofs(angle);
      peak = Math.max(peak, angle[0]);
    }
    const zeta = kd / (2 * Math.sqrt(kp * inertia));
    const overshoot = Math.exp((-zeta * Math.PI) / Math.sqrt(1 - zeta * zeta)); // 52.7 %
    expect((peak - goal) / goal).toBeCloseTo(overshoot, 1);
  });
});

describe('a hinge stop', () => {
  // A 0.6 m bar sticking out horizontally from a block that stands on the ground; gravity turns it
  // down about its hinge. The servo is off (kp = kd = 0): only the joint's stop can hold it.
  const rig = (range: [number, number]) => bench({
    gravity: -9.81,
    bodies: [
      { name: 'block', mass: 100, inertia: [16, 16, 16], com: [0, 0.5, 0], shape: { type: 'box', size: [1, 1, 1] } },
      { name: 'bar', mass: 1, inertia: [0.03, 0.0004, 0.03], com: [0, 0.9, 0.8], shape: { type: 'box', size: [0.05, 0.05, 0.6] }, collides: false },
    ],
    joints: [{ name: 'hinge', type: 'hinge', parent: 'block', child: 'bar', anchor: [0, 0.9, 0.5], torqueLimit: 100,
      dofs: [{ name: 'droop', axis: [1, 0, 0], range, kp: 0, kd: 0 }] }],
    statics: [{ name: 'ground', shape: 'plane', normal: [0, 1, 0], offset: 0, friction: 1 }],
  });

  /** Lets the bar hang for 2 s: its final and largest droop (degrees). */
  const hang = async (range: [number, number]) => {
    const core = await newCore(rig(range));
    const angle = new Float64Array(1);
    let most = 0;
    for (let k = 0; k < 1000; k++) {
      core.step(1);
      core.readDofs(angle);
      most = Math.max(most, angle[0]);
    }
    return { final: angle[0] / RAD, most: most / RAD };
  };

  it('holds the load at the end of its range', async () => {
    const { final, most } = await hang([-10, 10]);
    expect(final).toBeGreaterThan(9);
    expect(final).toBeLessThan(11);
    expect(most).toBeLessThan(12);
  });

  it('without the stop, the same load swings the bar far down', async () => {
    expect((await hang([-179, 179])).most).toBeGreaterThan(80);
  });
});

describe('a blown-up run', () => {
  it('stops when a state is no longer a finite number, and names the body', async () => {
    const b = await platformBundle();
    const floating = { ...b, scene: { ...b.scene, physics: { ...b.scene.physics, gravity: 0 }, statics: [], water: undefined, runEnd: undefined } };
    const core = await newCore(floating);
    // An infinite gain scale (no file can hold one; the core must still catch what it does).
    const gainScale = new Float64Array(core.dofCount).fill(NaN);
    gainScale[floating.character.dofIndex('elbow_l.flex')] = Infinity;
    core.apply({ ...target(core.dofCount, { [floating.character.dofIndex('elbow_l.flex')]: 1 }), gainScale });
    expect(core.step(100)).toBe(STATUS.blownUp);
    expect(core.stepCount).toBeLessThan(100);
    expect(core.blowUpMessage()).toMatch(/^the simulation blew up at t = [0-9.]+ s: \w+'s state stopped being a finite number \(NaN\); stepping stopped$/);
    const at = core.stepCount;
    core.step(10);
    expect(core.stepCount).toBe(at);
  });

  it('stops when a body passes the scene\'s speed limit, at the step it does', async () => {
    // A ball in free fall with a 3 m/s limit: it passes 3 m/s at t = 3 / g.
    const core = await newCore(bench({ gravity: -9.81, maxSpeed: 3, bodies: [sphere('ball', 1, 0.01, [0, 0, 0])], joints: [] }));
    expect(core.step(1000)).toBe(STATUS.blownUp);
    const expected = Math.ceil(3 / 9.81 / core.dt) * core.dt;
    expect(core.time).toBeCloseTo(expected, 9);
    const m = core.blowUpMessage()!;
    expect(m).toMatch(/ball moved at 3\.0 m\/s, past the scene's limit of 3 m\/s/);
    expect(core.blownUp).toBe(true);
  });

  it('does not stop a sound run', async () => {
    const core = await newCore(bench({ gravity: -9.81, maxSpeed: 3, bodies: [sphere('ball', 1, 0.01, [0, 0, 0])], joints: [] }));
    core.step(Math.floor(3 / 9.81 / core.dt) - 1);
    expect(core.status).toBe(STATUS.ok);
    expect(core.blowUpMessage()).toBeNull();
  });
});
