// The snowboarder (characters/snowboarder.json) on snow: 34 dofs, a board welded under both feet in
// a splayed, duck stance (bodies rotated in the zero pose), the half-pipe palette's crouch with its
// balance; and a caught edge throwing the rider while the uphill edge holds.
import { describe, expect, it } from 'vitest';
import { rotate, type V3 } from '../web/src/analysis/geometry';
import { parseCharacter, type CharacterDef } from '../web/src/model/character';
import type { SceneBundle } from '../web/src/model/bundle';
import { parsePalette, resolveAction } from '../web/src/model/palette';
import { parseScene } from '../web/src/model/scene';
import type { SimCore } from '../web/src/sim/SimCore';
import { loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { loadMotion, newCore, RAD, readModel } from './helpers';
import { MotionPlayer } from '../web/src/sim/MotionPlayer';
import { runMotion } from '../web/src/sim/runMotion';

const character = (): CharacterDef => parseCharacter('characters/snowboarder.json', readModel('characters/snowboarder.json'));

/** The snowboarder on a plane sloping down toward +Z (the way the rider faces at yaw 0, so the toe
 *  edge is the downhill one), placed square to it, with the pipes' snow. */
function slopeBundle(slopeDeg: number): SceneBundle {
  const c = character();
  const s = slopeDeg * RAD;
  const scene = parseScene('slope scene', JSON.stringify({
    format: 'airtime-scene', version: 1, id: 'slope', name: 'slope', sport: 'halfpipe', character: 'characters/snowboarder.json', palette: 'palettes/halfpipe.json',
    physics: { dt: 0.002, gravity: -9.81, contactErp: 0.2, contactCfm: 1e-5, jointErp: 0.6, maxSpeed: 60, solverIterations: 20 },
    duration: 4, placements: { start: { position: [0, 0.003, 0], yaw: 0, pitch: slopeDeg } }, defaultPlacement: 'start',
    statics: [{ name: 'slope', shape: 'plane', normal: [0, Math.cos(s), Math.sin(s)], offset: 0, friction: 0.3, surface: 'snow' }],
    contactMaterials: [
      { material: 'board base', surface: 'snow', friction: { along: 0.04, across: 0.4 }, axis: [1, 0, 0], softErp: 0.2, softCfm: 1e-4,
        edge: { hold: 3, blend: [5, 15], catch: { slip: 0.5, angle: 3, friction: 3 } } },
      { material: 'clothing', surface: 'snow', friction: 0.3, softErp: 0.2, softCfm: 1e-4 },
    ],
    stabilizer: { kind: 'lean', body: 'pelvis', ankles: ['foot_l', 'foot_r'], board: 'board', axis: [1, 0, 0], kp: 1500, kd: 150, maxForce: 250 },
    camera: { follow: 'pelvis', offset: [0, 2, -5] },
  }));
  const palette = parsePalette('palettes/halfpipe.json', readModel('palettes/halfpipe.json'), c);
  return { scene, character: c, palette };
}

function press(core: SimCore, action: string, x: number, y: number) {
  const { palette, character: c } = core.bundle;
  core.apply(resolveAction(palette.action(action)!, x, y, c));
}

function states(core: SimCore) {
  const s = new Float64Array(core.bundle.character.bodies.length * 13);
  core.readState(s);
  return s;
}

const upOf = (s: Float64Array, body: number) => rotate(s, body * 13 + 3, [0, 1, 0]);

describe('the snowboarder', () => {
  it('has the paper\'s 34 dofs: the diver\'s 32 and a third in each ankle, and a board under both feet', () => {
    const c = character();
    expect(c.dofs.length + 6).toBe(34);
    expect(c.joints.find((j) => j.name === 'ankle_l')!.dofs.map((d) => d.name)).toEqual(['plantar', 'invert', 'rotate']);
    expect(c.joints.filter((j) => j.child === 'board').map((j) => j.parent).sort()).toEqual(['foot_l', 'foot_r']);
    expect(c.stance).toBe('regular');
    // The stance: binding centres 0.50 m apart, the feet turned +15 / -15 degrees (a duck stance).
    const anchor = (n: string) => c.joints.find((j) => j.name === n)!.anchor;
    expect(anchor('binding_l')[0] - anchor('binding_r')[0]).toBeCloseTo(0.5, 6);
    const foot = c.bodies.find((b) => b.name === 'foot_l')!;
    expect(foot.quaternion.map((v) => Number(v.toFixed(6)))).toEqual([0, Number(Math.sin(7.5 * RAD).toFixed(6)), 0, Number(Math.cos(7.5 * RAD).toFixed(6))]);
  });

  it('stands still in its zero pose with every dof reading 0, the feet and board rigidly together', async () => {
    const core = await newCore(slopeBundle(0));
    const angles = new Float64Array(core.dofCount);
    core.readDofs(angles);
    expect(Math.max(...angles.map(Math.abs))).toBeLessThan(1e-9);
    const c = core.bundle.character;
    const [fl, fr, board] = ['foot_l', 'foot_r', 'board'].map((n) => c.bodyIndex(n));
    const relative = (s: Float64Array) => [fl, fr].map((f) => [0, 1, 2].map((k) => s[f * 13 + k] - s[board * 13 + k]));
    const before = relative(states(core));
    press(core, 'crouch-left', 0.5, 0.5);
    core.step(1000);
    const s = states(core);
    // Two seconds of crouching and balancing later the feet have not moved on the board (the welds
    // are rigid, the loop through the legs closes), and the rider stands.
    const after = relative(s);
    for (let f = 0; f < 2; f++) for (let k = 0; k < 3; k++) expect(Math.abs(after[f][k] - before[f][k])).toBeLessThan(2e-3);
    expect(upOf(s, c.bodyIndex('pelvis'))[1]).toBeGreaterThan(Math.cos(20 * RAD));
    expect(core.touchingMask).toBe(1 << board);
    core.readDofs(angles);
    expect(angles[c.dofIndex('knee_l.flex')] / RAD).toBeGreaterThan(40);
  });

  // On a 25 degree slope, square to the fall line, toes downhill, the pelvis held up by the
  // paper's lean stabilizer (bounded: it cannot hold a thrown rider): crouched, the rider stands on the uphill (heel) edge. Pointing the toes (plantar
  // 45 degrees) rolls the board flat, where its mu across (0.4) is less than tan 25 (0.47), so it
  // side-slips, and on over onto its downhill edge, the one that leads the slide: it catches, pins
  // the board and throws the rider down the hill. Toes up (-20) keeps the uphill edge in: it holds.
  async function sideslip(plantarDeg: number) {
    // Standing still across a steep slope, a rider stands plumb over the uphill edge: here the
    // balance controller measures in the ground's plane (the shipped rider's measures in the
    // board's, for the pipe, where it rides perpendicular to the snow).
    const bundle = slopeBundle(25);
    bundle.character.balance = { ...bundle.character.balance!, plane: 'ground' };
    const core = await newCore(bundle);
    core.setStabilizer(true);
    press(core, 'crouch-left', 0.5, 0.5);
    core.step(400);
    const c0 = core.bundle.character;
    const targets = new Float64Array(core.dofCount).fill(NaN);
    targets[c0.dofIndex('ankle_l.plantar')] = targets[c0.dofIndex('ankle_r.plantar')] = plantarDeg * RAD;
    core.apply({ duration: 0.2, targets, balance: { enabled: false, forward: 0, lateral: 0 } });
    const c = core.bundle.character;
    const board = c.bodyIndex('board');
    const z0 = states(core)[board * 13 + 2];
    let lowestUp = 1;
    let others = 0;
    for (let k = 0; k < 1000; k++) {
      core.step(1);
      others |= core.touchingMask & ~(1 << board);
      lowestUp = Math.min(lowestUp, upOf(states(core), c.bodyIndex('torso'))[1]);
    }
    // A fall: the torso pitched past 50 degrees and a body other than the board on the snow.
    const fell = lowestUp < Math.cos(50 * RAD) && others !== 0;
    return { core, fell, others, slide: states(core)[board * 13 + 2] - z0 };
  }

  it('catches its downhill edge when the toes roll it over in a side-slip, and falls', async () => {
    const { core, fell, others } = await sideslip(45);
    const e = core.edge()!;
    expect(e.caughtAt).toBeGreaterThan(0);
    expect(e.caughtSide).toBe(1); // the toe edge (+Z on the board)
    expect(fell).toBe(true);
    expect(others).not.toBe(0);
  });

  it('holds on its uphill edge with the toes up, and stays up', async () => {
    const { core, fell, others, slide } = await sideslip(-20);
    expect(core.edge()!.caughtAt).toBeUndefined();
    expect(Math.abs(slide)).toBeLessThan(0.05);
    expect(fell).toBe(false);
    expect(others).toBe(0);
    expect(core.edge()!.angleDeg).toBeLessThan(-5); // the heel edge is the lower
  });
});

describe('the palette\'s grabs', () => {
  // In the air (no gravity, nothing to touch), crouched, then each grab held: its hand reaches its
  // board zone (the judge's: within 0.12 m of the edge between the bindings) and the grip engages.
  for (const [action, hand, grip, z] of [['grab-front', 'forearm_r', 'toe_r', 0.125], ['grab-back', 'forearm_l', 'heel_l', -0.125]] as const)
    it(`${action}: the ${hand === 'forearm_r' ? 'rear' : 'front'} hand on the ${grip.split('_')[0]} edge, held by its grip`, async () => {
      const c = character();
      const scene = parseScene('air', JSON.stringify({
        format: 'airtime-scene', version: 1, id: 'air', name: 'air', sport: 'halfpipe', character: 'c', palette: 'p',
        physics: { dt: 0.002, gravity: 0, contactErp: 0.2, contactCfm: 1e-5, jointErp: 0.6, maxSpeed: 60, solverIterations: 20 },
        duration: 2, placements: { start: { position: [0, 5, 0], yaw: 0 } }, defaultPlacement: 'start', statics: [],
        camera: { follow: 'pelvis', offset: [0, 2, -5] },
      }));
      const core = await newCore({ scene, character: c, palette: parsePalette('palettes/halfpipe.json', readModel('palettes/halfpipe.json'), c) });
      press(core, 'crouch-left', 0.5, 0.5);
      core.step(300);
      press(core, action, 0.5, 0.2);
      core.step(400);
      const s = states(core);
      const h = c.bodyIndex(hand), b = c.bodyIndex('board');
      const at = (body: number, p: V3) => rotate(s, body * 13 + 3, p).map((v, i) => v + s[body * 13 + i]);
      const handAt = at(h, [0, -0.17, 0]);
      let nearest = Infinity;
      for (let x = -0.25; x <= 0.25; x += 0.01) {
        const p = at(b, [x, 0.01, z]);
        nearest = Math.min(nearest, Math.hypot(p[0] - handAt[0], p[1] - handAt[1], p[2] - handAt[2]));
      }
      expect(nearest).toBeLessThan(0.12);
      expect(core.gripEngaged(c.grips.findIndex((g) => g.name === grip))).toBe(true);
    });
});

describe('the half-pipe run, bit for bit', () => {
  // The edge model's state (a dug-in edge, the first catch) is part of the snapshot: a run from a
  // restored snapshot, or after a reset, gives the same bits as the first.
  it('rides the bench run to the same hash after a reset and from a restored snapshot', async () => {
    const bundle = await loadSceneBundle(nodeReader, 'halfpipe-18ft');
    const motion = loadMotion('bench/halfpipe-ride.json');
    const core = await newCore(bundle);
    const first = runMotion(core, motion).stateHash;
    expect(runMotion(core, motion).stateHash).toBe(first);
    const fresh = await newCore(bundle);
    expect(runMotion(fresh, motion).stateHash).toBe(first);
    // Half way, then restored: the second half again.
    const half = await newCore(bundle);
    const player = new MotionPlayer(half);
    player.start(motion.events);
    const halfSteps = Math.round(motion.duration! / 2 / half.dt);
    player.advance(halfSteps);
    const snap = half.saveSnapshot();
    player.advance(halfSteps);
    const end = half.stateHash();
    expect(end).toBe(first);
    half.loadSnapshot(snap);
    player.resume(motion.events);
    player.advance(halfSteps);
    expect(half.stateHash()).toBe(end);
    expect(half.edge()!.caughtAt).toBe(core.edge()!.caughtAt);
  });
});
