// The core's sport-neutral mechanisms for snow, each on a bench and checked against a computation
// made here: height-field terrain (which sample is where), a profile swept across its width,
// equipment welded to a segment with a fixed joint, and anisotropic contact materials (a ski
// slides along its length and holds across it).
import { describe, expect, it } from 'vitest';
import { checkSceneAgainstCharacter, parseScene } from '../web/src/model/scene';
import { ModelError } from '../web/src/model/check';
import type { ResolvedAction } from '../web/src/model/palette';
import { bench, sphere } from './benches';
import { newCore } from './helpers';

const G = 9.81;
const RADIUS = 0.05;

/** Runs `seconds` and returns body `b`'s state (px py pz qx qy qz qw vx vy vz wx wy wz). */
function settle(core: Awaited<ReturnType<typeof newCore>>, seconds: number, b = 0): number[] {
  core.step(Math.round(seconds / core.dt));
  return Array.from(readAll(core).slice(b * 13, b * 13 + 13));
}

function readAll(core: Awaited<ReturnType<typeof newCore>>): Float64Array {
  const out = new Float64Array(core.bodyCount * 13);
  core.readState(out);
  return out;
}

describe('a triangle mesh from a scene file', () => {
  // A 4 m square at y = 0.25 (two triangles, counter-clockwise from above), centred at x = 1.
  const at = (x: number) => bench({
    gravity: -G,
    bodies: [{ ...sphere('ball', 1, 0.001, [x, 1, 0], true), shape: { type: 'sphere', radius: RADIUS } }],
    joints: [],
    statics: [{ name: 'deck', shape: 'mesh', center: [1, 0, 0], friction: 1,
      vertices: [[-2, 0.25, -2], [2, 0.25, -2], [2, 0.25, 2], [-2, 0.25, 2]], triangles: [[0, 2, 1], [0, 3, 2]] }],
  });

  it('holds a ball dropped inside it at its height, and lets one outside it fall past', async () => {
    const inside = settle(await newCore(at(2.5)), 1);
    expect(inside[1] - RADIUS).toBeCloseTo(0.25, 2);
    const outside = settle(await newCore(at(3.5)), 1);
    expect(outside[1]).toBeLessThan(-3);
  });
});

describe('a height field', () => {
  // 5 x 5 samples over 2 m x 2 m, all 0 but a raised plateau at columns 3-4 (x 0.5..1) and rows 0-1
  // (z -1..-0.5): a ball dropped over it must rest on it, dropped anywhere else on the ground.
  const heights = [0, 1, 2, 3, 4].map((r) => [0, 1, 2, 3, 4].map((c) => (c >= 3 && r <= 1 ? 0.5 : 0)));
  const at = (x: number, z: number) => bench({
    gravity: -G,
    bodies: [{ ...sphere('ball', 1, 0.001, [x, 1, z], true), shape: { type: 'sphere', radius: RADIUS } }],
    joints: [],
    statics: [{ name: 'ground', shape: 'heightfield', size: [2, 2], heights, center: [0, 0, 0], friction: 1 }],
  });

  it('puts sample (column c, row r) at x = -width/2 + c dx, z = -depth/2 + r dz', async () => {
    for (const [x, z, top] of [[0.75, -0.75, 0.5], [-0.75, -0.75, 0], [0.75, 0.75, 0], [-0.75, 0.75, 0]]) {
      const s = settle(await newCore(at(x, z)), 1.5);
      expect(s[1] - RADIUS, `ball dropped at (${x}, ${z})`).toBeCloseTo(top, 2);
      expect(Math.hypot(s[0] - x, s[2] - z)).toBeLessThan(0.01);
    }
  });

  it('is refused with a message when a row is short or a sample is not a number', () => {
    const scene = (statics: unknown) => JSON.stringify({
      format: 'airtime-scene', version: 1, id: 's', name: 's', sport: 'diving', character: 'c', palette: 'p',
      physics: { dt: 0.002, gravity: -9.81, contactErp: 0.2, contactCfm: 1e-5, jointErp: 0.6, maxSpeed: 60, solverIterations: 20 },
      duration: 5, placements: { start: { position: [0, 0, 0], yaw: 0 } }, defaultPlacement: 'start',
      statics, camera: { follow: 'b', offset: [3, 1, 0] },
    });
    const short = [{ name: 'g', shape: 'heightfield', size: [2, 2], heights: [[0, 0, 0], [0, 0]], center: [0, 0, 0], friction: 1 }];
    expect(() => parseScene('s.json', scene(short))).toThrow(ModelError);
    expect(() => parseScene('s.json', scene(short))).toThrow(/statics\[0\]\.heights\[1\].*every row needs 3 heights/);
    const nan = [{ name: 'g', shape: 'heightfield', size: [2, 2], heights: [[0, 0], [0, 'x']], center: [0, 0, 0], friction: 1 }];
    expect(() => parseScene('s.json', scene(nan))).toThrow(/heights\[1\]\[1\].*finite number/);
    const back = [{ name: 'g', shape: 'profile', size: [10, 0.5], profile: [[0, 0], [5, -1], [4, -2]], center: [0, 0, 0], friction: 1 }];
    expect(() => parseScene('s.json', scene(back))).toThrow(/profile\[2\].*z must increase/);
  });
});

describe('a profile swept across its width', () => {
  // A 25° slope from z = 0 to 10, then flat: the ball rolls down it and along the flat.
  const drop = Math.tan(25 * Math.PI / 180) * 10;
  const statics = [{ name: 'hill', shape: 'profile', size: [4, 0.25], profile: [[0, 0], [10, -drop], [40, -drop]], center: [0, 0, 0], friction: 1, thickness: 2 }];

  it('is sampled into the grid the core collides with', () => {
    const b = bench({ bodies: [sphere('ball', 1, 0.001, [0, 1, 1], true)], joints: [], statics });
    const s = b.scene.statics[0];
    if (s.shape !== 'heightfield') throw new Error('a profile becomes a height field');
    expect(s.grid.rows).toBe(161);
    expect(s.grid.columns).toBe(2);
    expect(s.center[2]).toBe(20); // the grid's middle: profile z 0..40
    const h = (z: number) => s.grid.heights[2 * Math.round(z / 0.25)];
    expect(h(0)).toBe(0);
    expect(h(5)).toBeCloseTo(-drop / 2, 12);
    expect(h(30)).toBeCloseTo(-drop, 12);
  });

  it('carries a ball down the slope at the speed the drop gives', async () => {
    // A solid ball rolling without slipping: v^2 = 2 g h / (1 + 2/5).
    const b = bench({ gravity: -G, bodies: [{ ...sphere('ball', 1, 0.4 * RADIUS * RADIUS, [0, RADIUS / Math.cos(25 * Math.PI / 180) + 0.001, 0.2], true), shape: { type: 'sphere', radius: RADIUS } }], joints: [], statics });
    const core = await newCore(b);
    let s = settle(core, 0.002);
    while (s[2] < 8 && core.time < 10) s = settle(core, 0.002);
    const fell = (s[2] - 0.2) * Math.tan(25 * Math.PI / 180); // the centre moves parallel to the slope
    expect(Math.hypot(s[7], s[8], s[9]) / Math.sqrt((2 * G * fell) / 1.4)).toBeCloseTo(1, 2);
    // Over the kink and along the flat, on the ground.
    while (s[2] < 15 && core.time < 10) s = settle(core, 0.01);
    expect(s[1] - RADIUS).toBeCloseTo(-drop, 2);
  });
});

describe('equipment on a fixed joint', () => {
  // A boot on a hinge servo (kp 10, kd 0.4) at its centre of mass, on a base 10^4 times heavier,
  // with a 1.7 m ski welded under it. The ski turns with the boot, never against it, and its
  // inertia is in the servo's response: the time to the first peak is pi / w_d for the whole unit.
  const ski = { name: 'ski', mass: 1.5, inertia: [0.3613, 0.3625, 0.0013], com: [0, 0.9, 0], shape: { type: 'box', size: [0.1, 0.02, 1.7] }, collides: false };
  const rig = (withSki: boolean) => bench({
    bodies: [sphere('base', 1e4, 1e3, [0, 1, 0]), { ...sphere('boot', 1, 0.05, [0, 1, 0]), inertia: [0.05, 0.05, 0.05] }, ...(withSki ? [ski] : [])],
    joints: [
      { name: 'ankle', type: 'hinge', parent: 'base', child: 'boot', anchor: [0, 1, 0], torqueLimit: 1e6, dofs: [{ name: 'turn', axis: [1, 0, 0], range: [-180, 180], kp: 10, kd: 0.4 }] },
      ...(withSki ? [{ name: 'binding', type: 'fixed', parent: 'boot', child: 'ski', anchor: [0, 0.9, 0] }] : []),
    ],
  });
  const firstPeak = async (withSki: boolean) => {
    const core = await newCore(rig(withSki));
    const action: ResolvedAction = { duration: 0, targets: Float64Array.from([0.3]) };
    core.apply(action);
    const angle = new Float64Array(1);
    let best = -Infinity, at = 0;
    const relative: number[] = [];
    for (let k = 0; k < 1000; k++) {
      core.step(1);
      core.readDofs(angle);
      if (angle[0] > best) [best, at] = [angle[0], core.time];
      if (withSki) {
        const s = readAll(core);
        // Boot and ski quaternions (x y z w) must stay equal: welded in the zero pose.
        const dotq = s[13 + 3] * s[26 + 3] + s[13 + 4] * s[26 + 4] + s[13 + 5] * s[26 + 5] + s[13 + 6] * s[26 + 6];
        relative.push(2 * Math.acos(Math.min(1, Math.abs(dotq))));
      }
      if (core.time > 1.2) break;
    }
    return { at, relative: Math.max(0, ...relative), bodies: core.bodyCount };
  };

  it('turns with its body and adds its inertia to the unit', async () => {
    const withSki = await firstPeak(true);
    expect(withSki.bodies).toBe(3); // the ski is a body: in frames, states and the trajectory export
    expect(withSki.relative).toBeLessThan(1e-4);
    const inertia = 0.05 + 0.3613 + 1.5 * 0.1 * 0.1; // the boot, the ski about its centre, its offset
    const wn = Math.sqrt(10 / inertia), zeta = 0.4 / (2 * Math.sqrt(10 * inertia));
    expect(withSki.at / (Math.PI / (wn * Math.sqrt(1 - zeta * zeta)))).toBeCloseTo(1, 1);
    const alone = await firstPeak(false);
    expect(alone.at).toBeLessThan(withSki.at / 2); // the bare boot is far quicker
  });

  it('is refused with dofs or a torque limit', () => {
    const bad = (joint: Record<string, unknown>) => () => bench({
      bodies: [sphere('base', 1, 0.01, [0, 1, 0]), sphere('ski', 1, 0.01, [0, 0.9, 0])],
      joints: [{ name: 'binding', type: 'fixed', parent: 'base', child: 'ski', anchor: [0, 0.9, 0], ...joint }],
    });
    expect(bad({ dofs: [{ name: 'x', axis: [1, 0, 0], range: [0, 1], kp: 1, kd: 1 }] })).toThrow(/joints\[0\]\.dofs.*a fixed joint has no dofs/);
    expect(bad({ torqueLimit: 10 })).toThrow(/torqueLimit.*no servo/);
  });
});

describe('contact materials', () => {
  // A ski on a 20° slope that falls away along +z. Ski base on snow: mu 0.05 along the ski, 0.8
  // across it (its edge). Pointing downhill it slides at g (sin - mu cos); turned across the
  // slope it holds, since 0.8 > tan 20°. The same ski with 0.05 both ways slides either way.
  const slope = 20 * Math.PI / 180;
  const skiBody = { name: 'ski', mass: 1.5, inertia: [0.3613, 0.3625, 0.0013], com: [0, 0.4, 0], shape: { type: 'box', size: [0.1, 0.02, 1.7] }, material: 'ski base' };
  const run = async (along: number, across: number, yawDeg: number) => {
    const b = bench({
      gravity: -G,
      bodies: [skiBody],
      joints: [],
      statics: [{ name: 'slope', shape: 'plane', normal: [0, Math.cos(slope), Math.sin(slope)], offset: 0, friction: 1, surface: 'snow' }],
      sceneExtra: { contactMaterials: [{ material: 'ski base', surface: 'snow', friction: { along, across }, axis: [0, 0, 1] }] },
    });
    b.scene.placements.start.yaw = yawDeg * Math.PI / 180;
    const core = await newCore(b);
    core.reset();
    const downhill = (s: number[]) => s[8] * -Math.sin(slope) + s[9] * Math.cos(slope);
    const s1 = settle(core, 1.0);
    const s2 = settle(core, 0.5);
    return { accel: (downhill(s2) - downhill(s1)) / 0.5, speed: Math.abs(downhill(s2)), sideways: Math.abs(s2[7]) };
  };

  it('slides a ski along its length at g (sin - mu cos)', async () => {
    const r = await run(0.05, 0.8, 0);
    expect(r.accel / (G * (Math.sin(slope) - 0.05 * Math.cos(slope)))).toBeCloseTo(1, 1);
    expect(r.sideways).toBeLessThan(0.01);
  });

  it('holds the ski across the slope on its edge', async () => {
    const r = await run(0.05, 0.8, 90);
    expect(r.speed).toBeLessThan(0.02);
  });

  it('slides across the slope too when the friction is the same both ways', async () => {
    const r = await run(0.05, 0.05, 90);
    expect(r.accel / (G * (Math.sin(slope) - 0.05 * Math.cos(slope)))).toBeCloseTo(1, 1);
  });

  it('names a material no body has, or a surface no static has', () => {
    const make = (m: Record<string, unknown>) => () => bench({
      bodies: [skiBody], joints: [],
      statics: [{ name: 'slope', shape: 'plane', normal: [0, 1, 0], offset: 0, friction: 1, surface: 'snow' }],
      sceneExtra: { contactMaterials: [{ material: 'ski base', surface: 'snow', friction: 0.1, ...m }] },
    });
    expect(make({ surface: 'ice' })).toThrow(/contactMaterials\[0\]\.surface.*no static has surface "ice" \(surfaces: snow\)/);
    expect(make({ axis: [0, 0, 2] })).toThrow(/axis.*unit vector/);
    const wax = make({ material: 'wax' })();
    expect(() => checkSceneAgainstCharacter('s.json', wax.scene, wax.character)).toThrow(/contactMaterials\[0\]\.material.*no body of character "bench" is made of "wax" \(materials: ski base\)/);
  });
});

describe('air', () => {
  // A 1 kg ball of radius 0.2 m with drag coefficient 0.5 falling through air of 1.2 kg/m^3 along its
  // axis reaches v_t = sqrt(2 m g / (rho Cd pi r^2)) = 16.1 m/s.
  const ball = { name: 'ball', mass: 1, inertia: [0.016, 0.016, 0.016], com: [0, 500, 0], shape: { type: 'sphere', radius: 0.2 }, collides: false, drag: { normal: 0.5, axial: 0.5 } };
  const fall = async (wind: number[]) => {
    const core = await newCore(bench({ gravity: -G, bodies: [ball], joints: [], sceneExtra: { air: { density: 1.2, wind } } }));
    return settle(core, 8);
  };

  it('slows a falling body to its terminal speed', async () => {
    const s = await fall([0, 0, 0]);
    expect(-s[8] / Math.sqrt((2 * G) / (1.2 * 0.5 * Math.PI * 0.04))).toBeCloseTo(1, 2);
  });

  it('carries it with the wind, each flow component dragging by its own speed (cross-flow)', async () => {
    // Across the ball's axis (y) the area is 2r x 2r and the drag m du/dt = -c u^2 with u = wind - vx,
    // c = rho Cd A / 2: u(t) = u0 / (1 + c u0 t).
    const s = await fall([5, 0, 0]);
    const c = 0.5 * 1.2 * 0.5 * (0.4 * 0.4);
    expect((5 - s[7]) / (5 / (1 + c * 5 * 8))).toBeCloseTo(1, 2);
  });

  it('is absent unless the scene has air: the fall is free', async () => {
    const core = await newCore(bench({ gravity: -G, bodies: [ball], joints: [] }));
    const s = settle(core, 2);
    expect(s[8] / (-G * 2)).toBeCloseTo(1, 6);
  });
});

describe('a body that does not collide', () => {
  it('passes through the ground (ODE pairs geoms when either side wants it: its category is empty)', async () => {
    const ghost = { ...sphere('ghost', 1, 0.001, [0, 0.5, 0], false), shape: { type: 'sphere', radius: RADIUS } };
    const solid = { ...sphere('solid', 1, 0.001, [1, 0.5, 0], true), shape: { type: 'sphere', radius: RADIUS } };
    const core = await newCore(bench({ gravity: -G, bodies: [ghost, solid], joints: [], statics: [{ name: 'ground', shape: 'plane', normal: [0, 1, 0], offset: 0, friction: 1 }] }));
    core.step(500);
    const s = readAll(core);
    expect(s[1]).toBeLessThan(-2); // fell through
    expect(s[13 + 1]).toBeCloseTo(RADIUS, 2); // rests on the ground
  });
});

describe('the touchdown sensor', () => {
  // A sole with a mast welded 1 m above it, dropped from rest tilted 10 degrees; a loose "hand"
  // above it lands 0.1 s later. The sensor sees the flight, the touchdown, the mast's angle to the
  // ground's normal and the other body's contact in the window.
  const rig = (hand: boolean) => {
    const b = bench({
      gravity: -G,
      bodies: [
        { name: 'sole', mass: 2, inertia: [0.02, 0.03, 0.02], com: [0, 1.25, 0], shape: { type: 'box', size: [0.3, 0.05, 0.3] } },
        { ...sphere('top', 0.5, 0.001, [0, 2.25, 0], false), shape: { type: 'sphere', radius: RADIUS } },
        ...(hand ? [{ ...sphere('hand', 0.5, 0.001, [1, 1.3, 0], true), shape: { type: 'sphere', radius: RADIUS } }] : []),
      ],
      joints: [{ name: 'mast', type: 'fixed', parent: 'sole', child: 'top', anchor: [0, 1.25, 0] }],
      statics: [{ name: 'ground', shape: 'plane', normal: [0, 1, 0], offset: 0, friction: 1 }],
      sceneExtra: { touchdown: { bodyAxis: { from: ['sole', 'sole'], to: 'top' }, landing: ['sole'], minAir: 0.3, window: 1 } },
    });
    b.scene.placements.start.pitch = 10 * Math.PI / 180;
    return b;
  };

  it('records the landing: time, air time and the body axis against the normal of the ground', async () => {
    const core = await newCore(rig(false));
    core.reset();
    // The placement turns the rig about the origin: the sole's centre comes to 1.25 cos 10° and its
    // lowest corner half its depth and height lower.
    const a = 10 * Math.PI / 180;
    const drop = 1.25 * Math.cos(a) - (0.15 * Math.sin(a) + 0.025 * Math.cos(a));
    core.step(300);
    const t = core.touchdown()!;
    expect(t.time).toBeCloseTo(Math.sqrt((2 * drop) / G), 2);
    expect(t.airtime).toBeCloseTo(t.time, 6); // in the air from the start
    expect(t.axisErrorDeg).toBeCloseTo(10, 0);
    expect(t.otherContact).toBe(false);
    core.step(600);
    const closed = core.touchdown()!;
    expect(closed.windowClosed).toBe(true);
    // The landing impact: in the 1 s window the ground stops the fall (m v) and holds the weight
    // (m g 1 s), so its peak is above their mean, and below all of m v delivered in one step.
    const v = G * t.time;
    expect(closed.impact).toBeGreaterThan(1 + v / (G * 1));
    expect(closed.impact).toBeLessThan(1 + v / (G * core.dt));
  });

  it('reads a harder landing as a larger impact', async () => {
    const impact = async (height: number) => {
      const b = rig(false);
      b.scene.placements.start.position = [0, height, 0];
      const core = await newCore(b);
      core.reset();
      core.step(1500);
      return core.touchdown()!.impact;
    };
    expect(await impact(2)).toBeGreaterThan(await impact(0));
  });

  it('flags another body touching within the window after touchdown', async () => {
    const core = await newCore(rig(true));
    core.reset();
    core.step(800); // past the window: 0.49 s + 1 s
    const t = core.touchdown()!;
    expect(t.otherContact).toBe(true);
    expect(t.windowClosed).toBe(true);
  });
});

describe('the stabilizer', () => {
  // A 1 m, 10 kg post on a 0.2 m base, started 30 degrees off upright: its centre of mass is 0.15 m
  // past the edge it pivots on, so gravity topples it with 14.7 N m unless the stabilizer holds it;
  // a 5 N m bound cannot.
  const rig = (maxTorque: number) => {
    const b = bench({
      gravity: -G,
      bodies: [{ name: 'post', mass: 10, inertia: [0.867, 0.0667, 0.867], com: [0, 0.5, 0], shape: { type: 'box', size: [0.2, 1, 0.2] } }],
      joints: [],
      statics: [{ name: 'ground', shape: 'plane', normal: [0, 1, 0], offset: 0, friction: 1 }],
      sceneExtra: { stabilizer: { kind: 'upright', body: 'post', kp: 200, kd: 20, maxTorque } },
    });
    b.scene.placements.start = { position: [0, 0.06, 0], yaw: 0, pitch: 30 * Math.PI / 180 };
    return b;
  };
  const tiltAfter = async (maxTorque: number, on: boolean) => {
    const core = await newCore(rig(maxTorque));
    core.reset();
    core.setStabilizer(on);
    core.step(1000);
    const s = readAll(core);
    const up = [2 * (s[3] * s[4] - s[6] * s[5]), 1 - 2 * (s[3] * s[3] + s[5] * s[5]), 2 * (s[4] * s[5] + s[6] * s[3])];
    return Math.acos(Math.min(1, up[1])) * 180 / Math.PI;
  };

  it('is off until turned on: the post topples', async () => {
    expect(await tiltAfter(100, false)).toBeGreaterThan(60);
  });

  it('holds the post upright when on', async () => {
    expect(await tiltAfter(100, true)).toBeLessThan(2);
  });

  it('cannot hold it with a bound below the toppling torque', async () => {
    expect(await tiltAfter(5, true)).toBeGreaterThan(60);
  });

  it('is refused when the scene has none', async () => {
    const core = await newCore(bench({ bodies: [sphere('b', 1, 0.01, [0, 1, 0])], joints: [] }));
    expect(() => core.setStabilizer(true)).toThrow(/no stabilizer/);
  });
});

describe('scene references to bodies', () => {
  it('name a stabilizer or touchdown body the character lacks', () => {
    const make = (extra: Record<string, unknown>) => bench({ bodies: [sphere('pelvis', 1, 0.01, [0, 1, 0]), sphere('ski', 1, 0.01, [0, 0, 0])], joints: [], sceneExtra: extra });
    const stab = make({ stabilizer: { kind: 'upright', body: 'pelvs', kp: 1, kd: 1, maxTorque: 1 } });
    expect(() => checkSceneAgainstCharacter('s.json', stab.scene, stab.character)).toThrow(/stabilizer\.body.*no body named "pelvs"/);
    const td = make({ touchdown: { bodyAxis: { from: ['ski', 'ski'], to: 'head' }, landing: ['ski'] } });
    expect(() => checkSceneAgainstCharacter('s.json', td.scene, td.character)).toThrow(/touchdown\.bodyAxis\.to.*no body named "head"/);
    expect(() => make({ touchdown: { bodyAxis: { from: ['ski', 'ski'], to: 'pelvis' }, landing: ['ski'], windw: 1 } })).toThrow(/unknown field "windw" \(did you mean "window"\?\)/);
  });
});
