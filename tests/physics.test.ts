// Physical sanity of the core on the diver: PD servos reach their targets on every kind of joint,
// a diver enters the water, blow-ups are caught. (Free flight is checked over every preset in
// presets.test.ts; single mechanisms against closed-form answers in mechanisms.test.ts.)
import { describe, expect, it } from 'vitest';
import type { SceneBundle } from '../web/src/model/bundle';
import type { ResolvedAction } from '../web/src/model/palette';
import { STATUS } from '../web/src/sim/abi';
import { runMotion } from '../web/src/sim/runMotion';
import { loadMotion, newCore, platformBundle, PRESET_DIVE, RAD } from './helpers';

/** The diver floating in empty space: no gravity, nothing to touch, no water. */
async function floatingBundle(): Promise<SceneBundle> {
  const b = await platformBundle();
  return {
    ...b,
    scene: { ...b.scene, physics: { ...b.scene.physics, gravity: 0 }, statics: [], water: undefined, runEnd: undefined },
  };
}

function poseAction(bundle: SceneBundle, degrees: Record<string, number>, duration: number): ResolvedAction {
  const targets = new Float64Array(bundle.character.dofs.length).fill(NaN);
  for (const [id, deg] of Object.entries(degrees)) targets[bundle.character.dofIndex(id)] = deg * RAD;
  return { duration, targets };
}

function cross(a: number[], b: number[]): number[] {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
/** v rotated by the quaternion (x, y, z, w). */
function rotate(q: number[], v: number[]): number[] {
  const u = [q[0], q[1], q[2]];
  const t = cross(u, v).map((c) => 2 * c);
  const ut = cross(u, t);
  return [0, 1, 2].map((i) => v[i] + q[3] * t[i] + ut[i]);
}
function rotateInverse(q: number[], v: number[]): number[] {
  return rotate([-q[0], -q[1], -q[2], q[3]], v);
}

describe('PD servos', () => {
  it('bring every kind of joint to a target pose and hold it', async () => {
    const bundle = await floatingBundle();
    const core = await newCore(bundle);
    const pose: Record<string, number> = {
      'waist.flex': 30, 'waist.bend': 10, 'waist.twist': 15,
      'neck.flex': 20, 'neck.twist': -20,
      'shoulder_l.flex': 70, 'shoulder_l.abduct': 30, 'shoulder_l.twist': 20,
      'shoulder_r.flex': 120, 'shoulder_r.abduct': 10,
      'elbow_l.flex': 60, 'elbow_r.flex': 90,
      'hip_l.flex': 60, 'hip_l.abduct': 10, 'hip_l.twist': 10,
      'hip_r.flex': 20, 'hip_r.abduct': -10,
      'knee_l.flex': 45, 'knee_r.flex': 100,
      'ankle_l.plantar': 20, 'ankle_l.invert': 10, 'ankle_r.plantar': -15,
    };
    core.apply(poseAction(bundle, pose, 0.3));
    core.step(Math.round(1.5 / core.dt));
    expect(core.status).toBe(STATUS.ok);
    const angles = new Float64Array(core.dofCount);
    const targets = new Float64Array(core.dofCount);
    core.readDofs(angles, targets);
    bundle.character.dofs.forEach((d, i) => {
      const want = (pose[d.id] ?? 0) * RAD;
      expect(targets[i], `${d.id} target`).toBeCloseTo(want, 12);
      expect(Math.abs(angles[i] - want) / RAD, `${d.id} tracking error (deg)`).toBeLessThan(1.5);
    });
  });

  it('interpolate the target linearly over the action duration', async () => {
    const bundle = await floatingBundle();
    const core = await newCore(bundle);
    core.apply(poseAction(bundle, { 'knee_l.flex': 90 }, 0.4));
    const targets = new Float64Array(core.dofCount);
    const angles = new Float64Array(core.dofCount);
    const knee = bundle.character.dofIndex('knee_l.flex');
    core.step(Math.round(0.1 / core.dt));
    core.readDofs(angles, targets);
    expect(targets[knee] / RAD).toBeCloseTo(22.5, 6);
    core.step(Math.round(0.3 / core.dt));
    core.readDofs(angles, targets);
    expect(targets[knee] / RAD).toBeCloseTo(90, 9);
  });
});

describe('water entry', () => {
  it('takes the preset diver into the water head first within 10 degrees of vertical', async () => {
    const core = await newCore();
    const result = runMotion(core, loadMotion(PRESET_DIVE));
    expect(result.blownUp).toBe(false);
    const e = result.entry!;
    expect(e.firstTouch).toBeDefined();
    expect(e.submerged).toBeGreaterThan(e.firstTouch!);
    expect(e.angleAtTouchDeg!).toBeLessThan(10);
    expect(e.meanAngleDeg!).toBeLessThan(10);
    expect(e.cost).toBeGreaterThan(0);
  });
});

describe('blow-up detection', () => {
  it('flags a simulation that explodes and stops stepping instead of hanging', async () => {
    const b = await floatingBundle();
    const wild: SceneBundle = {
      ...b,
      character: {
        ...b.character,
        joints: b.character.joints.map((j) => ({ ...j, torqueLimit: 1e9, dofs: j.dofs.map((d) => ({ ...d, kp: 1e9, kd: 1e-6 })) })),
      },
    };
    const core = await newCore(wild);
    core.apply(poseAction(wild, { 'elbow_l.flex': 120, 'knee_l.flex': 120, 'waist.twist': 40 }, 0));
    const status = core.step(5000);
    expect(status).toBe(STATUS.blownUp);
    expect(core.lastError()).toMatch(/blew up at t = [0-9.]+ s/);
    const stepsAtStop = core.stepCount;
    expect(stepsAtStop).toBeLessThan(5000);
    core.step(100);
    expect(core.stepCount).toBe(stepsAtStop);
  });
});
