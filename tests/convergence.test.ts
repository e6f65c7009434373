// The solver-accuracy readings behind `airtime converge`: a joint's anchor separation, read from
// where its two bodies put the anchor, and the state as the free flight begins.
import { describe, expect, it } from 'vitest';
import { jointGaps, takeoffOf } from '../web/src/analysis/convergence';
import { loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import type { TrajectoryFrame } from '../web/src/sim/runMotion';

const bundle = await loadSceneBundle(nodeReader, 'platform-5m');
const C = bundle.character;
const zeroPose = (): number[][] => C.bodies.map((b) => [...b.com, ...b.quaternion, 0, 0, 0, 0, 0, 0]);
const frame = (t: number, bodies: number[][], touching: number[]): TrajectoryFrame => ({ t, bodies, touching });

describe('jointGaps', () => {
  it('reads no separation in the zero pose, where every joint was built', () => {
    const gaps = jointGaps(C, [frame(0, zeroPose(), [0])]);
    expect(gaps.touching).toBeLessThan(1e-12);
    expect(gaps.free).toBe(0);
  });

  it('reads a body moved off its joint as that joint\'s gap, apart for touching and free frames', () => {
    const bodies = zeroPose();
    const head = C.bodies.findIndex((b) => b.name === 'head'); // a leaf: only the neck holds it
    bodies[head][0] += 0.01;
    const gaps = jointGaps(C, [frame(0, zeroPose(), [0]), frame(0.01, bodies, [])]);
    expect(gaps.free).toBeCloseTo(0.01, 12);
    expect(gaps.touching).toBeLessThan(1e-12);
    expect(gaps.worstJoint).toBe('neck');
  });

  it('follows the body\'s rotation: a head turned half round its left-right axis moves the anchor', () => {
    const bodies = zeroPose();
    const head = C.bodies.findIndex((b) => b.name === 'head');
    const neck = C.joints.find((j) => j.name === 'neck')!;
    // (1, 0, 0, 0) is a half turn about the world's X; composed with the zero-pose orientation q
    // (turn * q) it turns the head in the world, and the anchor's offset from the centre of mass
    // keeps its x and flips its y and z.
    const [x, y, z, w] = C.bodies[head].quaternion;
    bodies[head].splice(3, 4, w, -z, y, -x);
    const gaps = jointGaps(C, [frame(0, bodies, [])]);
    const com = C.bodies[head].com;
    expect(gaps.free).toBeCloseTo(2 * Math.hypot(neck.anchor[1] - com[1], neck.anchor[2] - com[2]), 9);
    expect(gaps.free).toBeGreaterThan(0.05);
    expect(gaps.worstJoint).toBe('neck');
  });
});

describe('takeoffOf', () => {
  it('is the first frame of the longest flight, with the centre of mass\' upward speed then', () => {
    const moving = (vy: number) => C.bodies.map((b) => [...b.com, ...b.quaternion, 0, vy, 0, 0, 0, 0]);
    const frames = [frame(0, moving(0), [11]), frame(0.01, moving(0.5), [11]), frame(0.02, moving(2), []), frame(0.03, moving(1.9), []),
      frame(0.04, moving(1.8), []), frame(0.05, moving(1.7), [])];
    const t = takeoffOf(C, frames, null)!;
    expect(t.t).toBeCloseTo(0.02, 12);
    expect(t.verticalSpeed).toBeCloseTo(2, 12);
    expect(t.momentum).toBeLessThan(1e-9); // all bodies moving together: no angular momentum
  });
});
