// The board-on-snow edge model (the scene's contactMaterials[].edge, the core's sim_set_contact_edge)
// on a bench: a snowboard with a heavy post welded on it, the post held upright by the scene's
// stabilizer so the board keeps the roll it was built with. Flat, the board skids across; on edge it
// holds; on edge and moving, its sidecut turns it on a radius of sidecut x cos(edge angle); sliding
// sideways onto a lowered leading edge catches it and the rig is thrown.
import { describe, expect, it } from 'vitest';
import { rotate, type V3 } from '../web/src/analysis/geometry';
import type { SimCore } from '../web/src/sim/SimCore';
import { bench } from './benches';
import { newCore, RAD } from './helpers';

const SIDECUT = 7.5;
const BOARD = { length: 1.55, thickness: 0.02, width: 0.25, mass: 3.6 };
const EDGE = { hold: 3, blend: [5, 15], catch: { slip: 0.5, angle: 3, friction: 3 } };

/**
 * A board rolled `rollDeg` about its long axis (X; + tips its up axis toward +Z, lowering the +Z edge) on a plane
 * tilted `slopeDeg` down toward `downhill` ('along': +X, 'across': -Z), with a 60 kg post 0.6 m above
 * it held upright by the stabilizer (when `held`).
 */
function rig(o: { rollDeg: number; slopeDeg: number; downhill: 'along' | 'across'; held?: boolean; sidecut?: boolean }) {
  const roll = o.rollDeg * RAD, slope = o.slopeDeg * RAD;
  // The plane through the origin, its normal tilted away from the downhill direction, and the
  // board lying on it: the tilt of the plane, then the roll about the board's own long axis.
  const tilt: Quat = o.downhill === 'along' ? axisAngle([0, 0, 1], -slope) : axisAngle([1, 0, 0], -slope);
  const normal = rotate(tilt, 0, [0, 1, 0]);
  const board = multiply(tilt, axisAngle([1, 0, 0], roll));
  // The board's centre above the plane: its lowered edge just touching (half the width rolled, half the thickness).
  const lift = 0.5 * BOARD.width * Math.abs(Math.sin(roll)) + 0.5 * BOARD.thickness * Math.cos(roll) + 0.002;
  const centre = normal.map((v) => v * lift);
  const { mass, length: l, thickness: h, width: w } = BOARD;
  return bench({
    gravity: -9.81,
    bodies: [
      { name: 'post', mass: 60, inertia: [4, 1, 4], com: [centre[0], centre[1] + 0.6, centre[2]], shape: { type: 'sphere', radius: 0.1 }, collides: false },
      {
        name: 'board', mass, inertia: [(mass / 12) * (h * h + w * w), (mass / 12) * (l * l + w * w), (mass / 12) * (l * l + h * h)],
        com: centre, shape: { type: 'box', size: [l, h, w] }, material: 'board base',
        ...(o.sidecut === false ? {} : { sidecut: SIDECUT }),
        rotation: rotationField(board),
      },
    ],
    joints: [{ name: 'weld', type: 'fixed', parent: 'post', child: 'board', anchor: centre }],
    statics: [{ name: 'slope', shape: 'plane', normal, offset: 0, friction: 0.3, surface: 'snow' }],
    sceneExtra: {
      contactMaterials: [{ material: 'board base', surface: 'snow', friction: { along: 0.04, across: 0.4 }, axis: [1, 0, 0], softErp: 0.2, softCfm: 1e-4, edge: EDGE }],
      stabilizer: { kind: 'upright', body: 'post', kp: 4000, kd: 400, maxTorque: 3000 },
    },
  });
}

type Quat = [number, number, number, number]; // x y z w
function axisAngle(axis: [number, number, number], angle: number): Quat {
  const s = Math.sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}
function multiply(a: Quat, b: Quat): Quat {
  const [ax, ay, az, aw] = a, [bx, by, bz, bw] = b;
  return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz];
}
/** A character file's `rotation` ({axis, degrees}) for a quaternion. */
function rotationField(q: Quat) {
  const s = Math.hypot(q[0], q[1], q[2]);
  if (s < 1e-12) return { axis: [1, 0, 0], degrees: 0 };
  return { axis: [q[0] / s, q[1] / s, q[2] / s], degrees: (2 * Math.atan2(s, q[3])) / RAD };
}

async function start(o: Parameters<typeof rig>[0]): Promise<SimCore> {
  const core = await newCore(rig(o));
  if (o.held !== false) core.setStabilizer(true);
  return core;
}

function bodyState(core: SimCore, body: number) {
  const s = new Float64Array(core.bundle.character.bodies.length * 13);
  core.readState(s);
  return s.slice(body * 13, body * 13 + 13);
}

/** World direction of a body axis from a state slice (quaternion x y z w at 3..6). */
const axisOf = (s: Float64Array, v: V3): V3 => rotate(s, 3, v);

const BOARD_BODY = 1;
const POST = 0;

describe('the edge model: flat skid, edged hold', () => {
  // Across a 25 degree slope (tan 0.47): more than the flat board's 0.4 across, far less than the
  // edge's hold of 3.
  it('a flat board skids sideways down a slope steeper than its flat mu across', async () => {
    const core = await start({ rollDeg: 0, slopeDeg: 25, downhill: 'across', sidecut: false });
    core.step(500);
    const s = bodyState(core, BOARD_BODY);
    // Down the slope is -Z: a skid of the order of (sin 25 - 0.4 cos 25) g t^2 / 2 = 0.3 m at 1 s.
    expect(s[2]).toBeLessThan(-0.15);
    expect(Math.abs(core.edge()!.angleDeg)).toBeLessThan(2);
  });

  it('the same board rolled 20 degrees onto its uphill edge holds', async () => {
    // Rolled +20 about X lowers the +Z edge (the uphill one when downhill is -Z): the trailing edge.
    // It settles onto the edge in the first 0.1 s, then holds.
    const core = await start({ rollDeg: 20, slopeDeg: 25, downhill: 'across', sidecut: false });
    core.step(100);
    const settled = bodyState(core, BOARD_BODY)[2];
    core.step(400);
    const s = bodyState(core, BOARD_BODY);
    expect(Math.abs(s[2] - settled)).toBeLessThan(0.005);
    const e = core.edge()!;
    expect(e.caughtAt).toBeUndefined();
    // Side +1 is the edge on cross(axis, up) = +Z, the lowered one: the edge angle reads + (~20 + 25 slope... about the plane: 20).
    expect(e.angleDeg).toBeGreaterThan(15);
  });

  it('slides along the board where it holds across (mu 0.04 along, a 5 degree slope)', async () => {
    const core = await start({ rollDeg: 20, slopeDeg: 5, downhill: 'along', sidecut: false });
    core.step(1000);
    const s = bodyState(core, BOARD_BODY);
    // (sin 5 - 0.04 cos 5) g t^2 / 2 = 0.93 m at 2 s (no air here).
    const expected = (Math.sin(5 * RAD) - 0.04 * Math.cos(5 * RAD)) * 9.81 * 2;
    expect(Math.abs(s[0] - expected)).toBeLessThan(0.05 * expected);
    expect(Math.abs(s[2])).toBeLessThan(0.05);
  });
});

describe('the sidecut carves a turn of radius sidecut x cos(edge angle)', () => {
  for (const rollDeg of [30, 45]) {
    it(`at ${rollDeg} degrees of edge, within 20 % of ${(SIDECUT * Math.cos(rollDeg * RAD)).toFixed(2)} m`, async () => {
      // Down a 6 degree slope along the board, from rest: the radius is the speed over the yaw rate
      // once it has some speed, read over the second and third seconds.
      const core = await start({ rollDeg, slopeDeg: 6, downhill: 'along' });
      core.step(750);
      const radii: number[] = [], edges: number[] = [];
      for (let k = 0; k < 10; k++) {
        core.step(50);
        const s = bodyState(core, BOARD_BODY);
        const speed = Math.hypot(s[7], s[8], s[9]);
        const up = axisOf(s, [0, 1, 0]);
        // The yaw rate about the slope's normal (the board's up is rolled off it).
        const n = [Math.sin(6 * RAD), Math.cos(6 * RAD), 0];
        const yawRate = s[10] * n[0] + s[11] * n[1] + s[12] * n[2];
        expect(up[1]).toBeGreaterThan(0.5);
        radii.push(speed / Math.abs(yawRate));
        edges.push(Math.abs(core.edge()!.angleDeg));
      }
      const r = radii.reduce((a, b) => a + b) / radii.length;
      // The post is held to world up, so on a slope the board's edge angle drifts a little with its
      // heading: the formula takes the angle the core measured.
      const edge = edges.reduce((a, b) => a + b) / edges.length;
      expect(Math.abs(edge - rollDeg)).toBeLessThan(6.5);
      const expected = SIDECUT * Math.cos(edge * RAD);
      console.log(`edge ${rollDeg}: measured ${edge.toFixed(1)} deg, radius ${r.toFixed(2)} m against ${expected.toFixed(2)} m`);
      expect(Math.abs(r - expected) / expected).toBeLessThan(0.2);
      expect(core.edge()!.caughtAt).toBeUndefined();
    });
  }

  it('turns toward the lowered edge, and not at all without a sidecut', async () => {
    const heading = async (sidecut: boolean) => {
      const core = await start({ rollDeg: 30, slopeDeg: 6, downhill: 'along', sidecut });
      core.step(1250);
      const s = bodyState(core, BOARD_BODY);
      return Math.atan2(-s[9], s[7]); // + toward +Z... the velocity's heading from +X toward -Z
    };
    // +30 about X lowers the +Z edge: the turn goes toward +Z (heading negative in this measure).
    expect(await heading(true)).toBeLessThan(-10 * RAD);
    expect(Math.abs(await heading(false))).toBeLessThan(1 * RAD);
  });
});

describe('catching an edge', () => {
  // Sliding sideways down a 25 degree slope (toward -Z) with 5 degrees of roll, past the 3 degree
  // catch angle and under the 5 degree start of the edge's blend (flat friction otherwise).
  it('the lowered leading edge catches past 0.5 m/s of slide, digs in and pins the board', async () => {
    // -5 about X lowers the -Z edge: the downhill, leading one. (That it throws a rider is
    // tests/snowboarder.test.ts's: this rig's post stands on its own.)
    const core = await start({ rollDeg: -5, slopeDeg: 25, downhill: 'across', sidecut: false });
    let slideAtCatch = 0;
    while (core.edge()!.caughtAt === undefined && core.stepCount < 750) {
      slideAtCatch = -bodyState(core, BOARD_BODY)[9];
      core.step(1);
    }
    const e = core.edge()!;
    expect(e.caughtAt).toBeGreaterThan(0);
    expect(e.caughtSide).toBe(-1);
    expect(slideAtCatch).toBeGreaterThan(0.45);
    core.step(50);
    expect(core.edge()!.dug).toBe(true);
    expect(Math.abs(bodyState(core, BOARD_BODY)[9])).toBeLessThan(0.05);
  });

  it('the lowered trailing edge does not catch: the board skids on, upright', async () => {
    const core = await start({ rollDeg: 4, slopeDeg: 25, downhill: 'across', sidecut: false });
    core.step(750);
    expect(core.edge()!.caughtAt).toBeUndefined();
    expect(axisOf(bodyState(core, POST), [0, 1, 0])[1]).toBeGreaterThan(Math.cos(10 * RAD));
    expect(bodyState(core, BOARD_BODY)[2]).toBeLessThan(-0.1);
  });
});

describe('edge model data', () => {
  it('refuses an up axis along the material axis, naming the field', () => {
    expect(() => bench({
      bodies: [{ name: 'board', mass: 3, inertia: [0.02, 0.7, 0.7], com: [0, 0.01, 0], shape: { type: 'box', size: [1.55, 0.02, 0.25] }, material: 'board base' }],
      joints: [],
      statics: [{ name: 'slope', shape: 'plane', normal: [0, 1, 0], offset: 0, friction: 0.3, surface: 'snow' }],
      sceneExtra: { contactMaterials: [{ material: 'board base', surface: 'snow', friction: 0.1, axis: [1, 0, 0], edge: { ...EDGE, up: [1, 0, 0] } }] },
    })).toThrow(/contactMaterials\[0\]\.edge\.up.*right angles/);
  });
});
