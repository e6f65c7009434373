// The paper's stabilizing force (section 4.2, scene `stabilizer` of kind "lean"): a bounded PD force
// on the pelvis against the lean of the ankles-to-centre-of-mass line out of the vertical plane
// through both ankles, only while the board is on the snow and never along the board. The rider
// glides down a plane sloping 8 degrees along the board, its own balance controller switched off
// so that only the stabilizer can keep it up.
import { describe, expect, it } from 'vitest';
import { rotate } from '../web/src/analysis/geometry';
import type { SceneBundle } from '../web/src/model/bundle';
import { parseCharacter } from '../web/src/model/character';
import { parsePalette, resolveAction } from '../web/src/model/palette';
import { parseScene } from '../web/src/model/scene';
import type { SimCore } from '../web/src/sim/SimCore';
import { newCore, RAD, readModel } from './helpers';

const SLOPE = 8 * RAD;

interface Options { maxForce?: number; on?: boolean; drop?: number; vertical?: 'world' | 'apparent' }

function glideBundle(o: Options = {}): SceneBundle {
  const character = parseCharacter('characters/snowboarder.json', readModel('characters/snowboarder.json'));
  // The board's uphill end just clear of the slope (the board is placed level).
  const y = 0.775 * Math.tan(SLOPE) + 0.003 + (o.drop ?? 0);
  const scene = parseScene('glide scene', JSON.stringify({
    format: 'airtime-scene', version: 1, id: 'glide', name: 'glide', sport: 'halfpipe', character: 'characters/snowboarder.json', palette: 'palettes/halfpipe.json',
    physics: { dt: 0.002, gravity: -9.81, contactErp: 0.2, contactCfm: 1e-5, jointErp: 0.6, maxSpeed: 60, solverIterations: 20 },
    duration: 6, placements: { start: { position: [0, y, 0], yaw: 0 } }, defaultPlacement: 'start',
    statics: [{ name: 'slope', shape: 'plane', normal: [Math.sin(SLOPE), Math.cos(SLOPE), 0], offset: 0, friction: 0.3, surface: 'snow' }],
    contactMaterials: [
      { material: 'board base', surface: 'snow', friction: { along: 0.04, across: 0.4 }, axis: [1, 0, 0], softErp: 0.2, softCfm: 1e-4,
        edge: { hold: 3, blend: [5, 15], catch: { slip: 0.5, angle: 3, friction: 3 } } },
      { material: 'clothing', surface: 'snow', friction: 0.3, softErp: 0.2, softCfm: 1e-4 },
    ],
    stabilizer: { kind: 'lean', body: 'pelvis', ankles: ['foot_l', 'foot_r'], board: 'board', axis: [1, 0, 0], kp: 1500, kd: 150,
      maxForce: o.maxForce ?? 250, vertical: o.vertical ?? 'world', on: o.on ?? true },
    camera: { follow: 'pelvis', offset: [0, 2, -5] },
  }));
  const palette = parsePalette('palettes/halfpipe.json', readModel('palettes/halfpipe.json'), character);
  return { scene, character, palette };
}

/** Crouch, then half a second later let go of balance (the ankles keep the crouch's -12 degrees,
 *  or hold `plantarDeg`). */
function crouchWithoutBalance(core: SimCore, plantarDeg = NaN) {
  const { palette, character: c } = core.bundle;
  core.apply(resolveAction(palette.action('crouch-left')!, 0.5, 0.5, c));
  core.step(250);
  const targets = new Float64Array(core.dofCount).fill(NaN);
  targets[c.dofIndex('waist.flex')] = 20 * RAD;
  targets[c.dofIndex('ankle_l.plantar')] = targets[c.dofIndex('ankle_r.plantar')] = plantarDeg * RAD;
  core.apply({ duration: 0.3, targets, balance: { enabled: false, forward: 0, lateral: 0 } });
}

/** Steps on, watching for a fall: a body other than the board on the snow. */
function ride(core: SimCore, steps: number, each?: (k: number) => void) {
  const board = core.bundle.character.bodyIndex('board');
  let fellAt = -1;
  for (let k = 0; k < steps; k++) {
    core.step(1);
    each?.(k);
    if (fellAt < 0 && (core.touchingMask & ~(1 << board)) !== 0) fellAt = core.time;
  }
  return fellAt;
}

const state = (core: SimCore) => {
  const s = new Float64Array(core.bodyCount * 13);
  core.readState(s);
  return s;
};

describe('the lean stabilizer', () => {
  it('keeps a gliding rider up that falls without it', async () => {
    const off = await newCore(glideBundle({ on: false }));
    crouchWithoutBalance(off);
    const fellOff = ride(off, 1500);
    expect(fellOff).toBeGreaterThan(0);
    expect(fellOff).toBeLessThan(3.5);

    const on = await newCore(glideBundle());
    crouchWithoutBalance(on);
    let lowestTorsoUp = 1;
    const torso = on.bundle.character.bodyIndex('torso');
    const fellOn = ride(on, 2750, () => { lowestTorsoUp = Math.min(lowestTorsoUp, rotate(state(on), torso * 13 + 3, [0, 1, 0])[1]); });
    expect(fellOn).toBe(-1);
    expect(lowestTorsoUp).toBeGreaterThan(Math.cos(35 * RAD));
    // Six seconds down the slope it is still gliding, at the speed of a board that only slides.
    const board = on.bundle.character.bodyIndex('board');
    const s = state(on);
    expect(Math.hypot(s[board * 13 + 7], s[board * 13 + 8], s[board * 13 + 9])).toBeGreaterThan(5);
    expect(Math.abs(on.stabilizer().leanDeg)).toBeLessThan(10);
  });

  it('acts only while the board touches: in the air it is off, to the bit', async () => {
    const on = await newCore(glideBundle({ drop: 0.4 }));
    const off = await newCore(glideBundle({ drop: 0.4, on: false }));
    for (const core of [on, off]) core.apply(resolveAction(core.bundle.palette.action('crouch-left')!, 0.5, 0.5, core.bundle.character));
    const board = on.bundle.character.bodyIndex('board');
    let airSteps = 0;
    for (let k = 0; k < 400 && !(on.touchingMask & (1 << board)); k++) {
      on.step(1);
      off.step(1);
      if (on.touchingMask & (1 << board)) break;
      airSteps += 1;
      expect(on.stabilizer().active).toBe(false);
      expect(on.stabilizer().force).toEqual([0, 0, 0]);
      expect(state(on)).toEqual(state(off));
    }
    // 0.4 m of fall is about 0.28 s: some 140 steps in the air, then it acts on the snow.
    expect(airSteps).toBeGreaterThan(100);
    // On the snow it acts in every step the board touches, and in most steps after the landing.
    let acting = 0;
    for (let k = 0; k < 250; k++) {
      on.step(1);
      const touching = (on.touchingMask & (1 << board)) !== 0;
      expect(on.stabilizer().active).toBe(touching);
      if (touching && Math.hypot(...on.stabilizer().force) > 0) acting += 1;
    }
    expect(acting).toBeGreaterThan(200);
  });

  it('never pushes along the board, even while it carves a turn', async () => {
    const core = await newCore(glideBundle({ maxForce: 3000 }));
    crouchWithoutBalance(core, 30);
    const board = core.bundle.character.bodyIndex('board');
    let acted = 0, biggest = 0;
    // The force is the one applied through the step, so it is checked against the board's axis at
    // the step's start.
    let axis = rotate(state(core), board * 13 + 3, [1, 0, 0]);
    ride(core, 2500, () => {
      const r = core.stabilizer();
      const before = axis;
      axis = rotate(state(core), board * 13 + 3, [1, 0, 0]);
      if (!r.active) return;
      const a = before;
      const f = r.force;
      const magnitude = Math.hypot(...f);
      biggest = Math.max(biggest, magnitude);
      expect(Math.abs(f[0] * a[0] + f[1] * a[1] + f[2] * a[2])).toBeLessThanOrEqual(1e-9 * Math.max(1, magnitude));
      acted += 1;
    });
    expect(acted).toBeGreaterThan(2000);
    expect(biggest).toBeGreaterThan(200);
  });

  it('cannot save a rider leaning past its bound, which a stronger one would hold', async () => {
    // Toes pointed 30 degrees without balance: the rider leans out over the heel edge.
    const bounded = await newCore(glideBundle({ maxForce: 250 }));
    crouchWithoutBalance(bounded, 30);
    let peak = 0;
    const fell = ride(bounded, 2750, () => { peak = Math.max(peak, Math.hypot(...bounded.stabilizer().force)); });
    expect(fell).toBeGreaterThan(0);
    expect(peak).toBeLessThanOrEqual(250 + 1e-9);

    const strong = await newCore(glideBundle({ maxForce: 3000 }));
    crouchWithoutBalance(strong, 30);
    expect(ride(strong, 2750)).toBe(-1);
  });

  it('is switched off and on by an action (a recorded press), and off it no longer holds the rider', async () => {
    const core = await newCore(glideBundle());
    crouchWithoutBalance(core);
    core.step(250);
    expect(core.stabilizer().active).toBe(true);
    const keep = new Float64Array(core.dofCount).fill(NaN);
    core.apply({ duration: 0.3, targets: keep, stabilizer: false });
    // Off, the rider without balance falls as the first test's does.
    const fell = ride(core, 1500, () => expect(core.stabilizer().active).toBe(false));
    expect(fell).toBeGreaterThan(0);
    core.apply({ duration: 0.3, targets: keep, stabilizer: true });
    core.step(1);
    expect(core.stabilizer().leanDeg).not.toBe(0);
  });

  it('replays to the same bits from a snapshot, the apparent vertical\'s filter included', async () => {
    const straight = await newCore(glideBundle({ vertical: 'apparent' }));
    crouchWithoutBalance(straight);
    straight.step(500);
    const snapshot = straight.saveSnapshot();
    straight.step(1000);
    const resumed = await newCore(glideBundle({ vertical: 'apparent' }));
    resumed.loadSnapshot(snapshot);
    resumed.step(1000);
    expect(resumed.stateHash()).toBe(straight.stateHash());
    expect(straight.stabilizer().active).toBe(true);
  });
});
