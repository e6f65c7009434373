// Recorded continuous controls (model/controlTrack.ts): the gamepad snowboarder's sticks, set live
// on a take every frame, saved in the motion file and replayed to the same bits in Node, from the
// start or from a saved state; a broken track gets a message naming the field.
import { describe, expect, it } from 'vitest';
import type { SceneBundle } from '../web/src/model/bundle';
import { parseCharacter } from '../web/src/model/character';
import { ControlTrack, quantizeControl } from '../web/src/model/controlTrack';
import { ModelError } from '../web/src/model/check';
import { parseMotion, serializeMotion, type Motion } from '../web/src/model/motion';
import { parsePalette } from '../web/src/model/palette';
import { parseScene } from '../web/src/model/scene';
import { runMotion } from '../web/src/sim/runMotion';
import { Take } from '../web/src/sim/Take';
import { newCore, RAD, readModel } from './helpers';

const CHANNELS = ['lean', 'crouch-height', 'bend', 'twist'];

/** The snowboarder with the ride palette (four channels) on a 8 degree slope along the board. */
function rideBundle(): SceneBundle {
  const character = parseCharacter('characters/snowboarder.json', readModel('characters/snowboarder.json'));
  const s = 8 * RAD;
  const scene = parseScene('ride test scene', JSON.stringify({
    format: 'airtime-scene', version: 1, id: 'ride-test', name: 'ride test', sport: 'ride', character: 'characters/snowboarder.json', palette: 'palettes/ride.json',
    physics: { dt: 0.002, gravity: -9.81, contactErp: 0.2, contactCfm: 1e-5, jointErp: 0.6, maxSpeed: 60, solverIterations: 20 },
    duration: 6, placements: { start: { position: [0, 0.775 * Math.tan(s) + 0.003, 0], yaw: 0 } }, defaultPlacement: 'start',
    statics: [{ name: 'slope', shape: 'plane', normal: [Math.sin(s), Math.cos(s), 0], offset: 0, friction: 0.3, surface: 'snow' }],
    contactMaterials: [
      { material: 'board base', surface: 'snow', friction: { along: 0.04, across: 0.4 }, axis: [1, 0, 0], softErp: 0.2, softCfm: 1e-4,
        edge: { hold: 3, blend: [5, 15], catch: { slip: 0.5, angle: 3, friction: 3 } } },
      { material: 'clothing', surface: 'snow', friction: 0.3, softErp: 0.2, softCfm: 1e-4 },
    ],
    stabilizer: { kind: 'lean', body: 'pelvis', ankles: ['foot_l', 'foot_r'], board: 'board', axis: [1, 0, 0], kp: 1500, kd: 150, maxForce: 250, vertical: 'apparent', on: true },
    camera: { follow: 'pelvis', offset: [0, 2, -5] },
  }));
  return { scene, character, palette: parsePalette('palettes/ride.json', readModel('palettes/ride.json'), character) };
}

/** A player's sticks at step k: smooth, different on each channel, crossing zero. */
function sticks(k: number, out: Float64Array): Float64Array {
  const t = k * 0.002;
  out[0] = 0.6 * Math.sin(1.3 * t);
  out[1] = t > 2 && t < 2.4 ? 1 : 0.3 * Math.sin(0.7 * t); // a crouch at 2 s
  out[2] = 0.2 * Math.cos(0.9 * t);
  out[3] = 0.5 * Math.sin(2.1 * t + 1);
  return out;
}

/** Drives a take live for `seconds`, a frame (8 steps) at a time, pressing the grab at 1.5 s. */
async function driveLive(seconds: number) {
  const core = await newCore(rideBundle());
  const take = new Take(core, 3000);
  take.rewind([{ t: 0, action: 'crouch', x: 0.5, y: 0.5 }], true);
  const values = new Float64Array(4);
  while (take.length < seconds / core.dt) {
    take.drive(sticks(take.length, values));
    if (take.length === 750) take.press('back-grab', 0.5, 0.65);
    if (take.length === 1000) take.press('crouch', 0.5, 0.3);
    take.advance(8);
  }
  const motion: Motion = { scene: 'ride-test', name: 'driven', duration: take.length * core.dt, events: [...take.eventList], controls: take.player.controls.toJson(CHANNELS) };
  return { core, take, motion };
}

describe('recorded controls', () => {
  it('quantize to hundredths, clamped to [-1, 1]', () => {
    expect(quantizeControl(0.123)).toBe(12);
    expect(quantizeControl(-0.126)).toBe(-13);
    expect(quantizeControl(3)).toBe(100);
    expect(quantizeControl(Number.NaN)).toBe(0);
  });

  it('go to the file form and back unchanged, merged by step then channel order', () => {
    const t = new ControlTrack(2);
    t.push(0, 1, 30);
    t.push(0, 0, -5);
    t.push(8, 1, 31);
    t.push(16, 3, 100);
    const json = t.toJson(CHANNELS);
    expect(json).toEqual({ 'crouch-height': [0, 30, 8, 31], lean: [0, -5], twist: [16, 100] });
    const back = ControlTrack.fromJson('f', json, CHANNELS);
    // Merged: within step 0 the lean (channel 0) comes before the crouch (channel 1).
    expect([...Array(back.length).keys()].map((i) => [back.step(i), back.channel(i), back.value(i)])).toEqual([[0, 0, -5], [0, 1, 30], [8, 1, 31], [16, 3, 100]]);
  });

  it('name what is wrong in a broken track', () => {
    const bad = (json: Record<string, number[]>) => () => ControlTrack.fromJson('ride.json', json, CHANNELS);
    expect(bad({ tilt: [0, 1] })).toThrow(/controls\.tilt.*"tilt" is not a channel of this palette \(lean, crouch-height, bend, twist\)/);
    expect(bad({ lean: [0, 1, 5] })).toThrow(/controls\.lean.*\[steps, value\] pairs/);
    expect(bad({ lean: [0, 101] })).toThrow(/controls\.lean\[1\].*from -100 to 100, not 101/);
    expect(bad({ lean: [-2, 1] })).toThrow(/controls\.lean\[0\].*whole number >= 0, not -2/);
    expect(bad({ lean: [0, 1] })).not.toThrow();
    expect(() => ControlTrack.fromJson('x', { tilt: [0, 1] }, CHANNELS)).toThrow(ModelError);
  });

  it('driven live on a take, replay from the saved file to the same bits in a fresh module', async () => {
    const { take, motion } = await driveLive(3);
    const live = take.summaryNow().stateHash;
    const changes = take.player.controls.length;
    expect(changes).toBeGreaterThan(take.length / 8); // more than one change a frame (8 steps)
    const text = serializeMotion(motion);
    const reread = parseMotion('driven.json', text);
    expect(reread.controls).toEqual(motion.controls);
    const replay = runMotion(await newCore(rideBundle()), reread);
    expect(replay.stateHash).toBe(live);
    // Without the controls, the same events give another run: the track is what drove it.
    const bare = runMotion(await newCore(rideBundle()), { ...reread, controls: undefined });
    expect(bare.stateHash).not.toBe(live);
  });

  it('replay from a saved state in the middle to the same bits, and cut where the player takes over', async () => {
    const { core, take, motion } = await driveLive(3);
    const end = take.length;
    const live = take.summaryNow().stateHash;
    // From a saved state half way: the take resimulates its recorded controls to the same end.
    const mid = take.stateAt(700);
    const other = new Take(await newCore(rideBundle()), 3000);
    other.player.setControls(ControlTrack.fromJson('m', motion.controls!, CHANNELS));
    other.rewind(motion.events, true);
    other.restore(mid);
    other.advance(end - 700);
    expect(other.summaryNow().stateHash).toBe(live);
    // Taking over at step 1200 drops what came after and goes on live from the state there.
    const before = take.player.controls.length;
    take.drive([0, 0, 0, 0], 1200);
    expect(core.stepCount).toBe(1200);
    expect(take.length).toBe(1200);
    expect(take.player.controls.length).toBeLessThan(before);
    for (let i = 0; i < take.player.controls.length; i++) expect(take.player.controls.step(i)).toBeLessThanOrEqual(1200);
  });
});
