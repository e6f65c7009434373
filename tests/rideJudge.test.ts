// The ride judge and its HUD on hand-made runs (a pelvis gliding down +z at 10 m/s through gates,
// a board flying parabolas while it yaws, hands placed on board zones, contact masks written here),
// then on the simulator: the gamepad snowboarder on the flags course, crouched at t = 0, rides
// 10 s without falling, and the page's take and the CLI's run get the same verdict.
import { describe, expect, it } from 'vitest';
import type { SceneBundle } from '../web/src/model/bundle';
import { parseCharacter } from '../web/src/model/character';
import { parsePalette } from '../web/src/model/palette';
import { checkSceneAgainstCharacter, parseScene } from '../web/src/model/scene';
import { runMotion } from '../web/src/sim/runMotion';
import type { RunRecord } from '../web/src/sim/runRecord';
import { Take } from '../web/src/sim/Take';
import { judgeRun, judgeTake, sportById } from '../web/src/sports';
import { ride } from '../web/src/sports/ride';
import type { RideVerdict } from '../web/src/sports/ride/rideJudge';
import { newCore, readModel } from './helpers';
import { axisAngle, mul, plus, rot, type Q, type V3 } from './quaternions';

const RAD = Math.PI / 180;

const CHARACTER = parseCharacter('characters/snowboarder.json', readModel('characters/snowboarder.json'));
const I = (n: string) => CHARACTER.bodyIndex(n);
const bit = (n: string) => 1 << I(n);

type Gate = { left: V3; right: V3 };
/** Gates across the run at z, 3 m wide about x = 0: left (as the rider goes down +z) is +x. */
const across = (z: number): Gate => ({ left: [1.5, 0, z], right: [-1.5, 0, z] });
const THREE = [across(10), across(20), across(30)];

/** A scene of the sport with a course (the judge reads its course, character and stance). */
function bundleWith(gates: Gate[]): SceneBundle {
  const scene = parseScene('ride judge test', JSON.stringify({
    format: 'airtime-scene', version: 1, id: 'ride-judge-test', name: 'ride judge test', sport: 'ride', character: 'characters/snowboarder.json', palette: 'palettes/ride.json',
    physics: { dt: 0.002, gravity: -9.81, contactErp: 0.2, contactCfm: 1e-5, jointErp: 0.6, maxSpeed: 60, solverIterations: 20 },
    duration: 5, placements: { start: { position: [0, 0.1, 0], yaw: -90 } }, defaultPlacement: 'start',
    statics: [{ name: 'snow', shape: 'plane', normal: [0, 1, 0], offset: 0, friction: 0.3, surface: 'snow' }],
    camera: { follow: 'pelvis', offset: [0, 2, -5] },
    course: { gates },
  }));
  return { scene, character: CHARACTER, palette: parsePalette('palettes/ride.json', readModel('palettes/ride.json'), CHARACTER) };
}

const G = 9.81, DT = 0.002, step = (s: number) => Math.round(s / DT);

interface Run {
  seconds: number;
  /** The pelvis's (and board's) x at time t; 0 by default. */
  x?: (t: number) => number;
  /** Flights [from, to) s, each a parabola of its own length, yawing `spin` degrees (about +Y,
   *  positive counter-clockwise from above) linearly through it. */
  flights?: { from: number; to: number; spin?: number }[];
  /** A hand on the board, in the board's frame, over [from, to) s. */
  grab?: { forearm: 'forearm_l' | 'forearm_r'; at: V3; from: number; to: number };
  /** Bodies also touching over [from, to) s. */
  touches?: { body: string; from: number; to: number }[];
  /** The torso rolled about the board's long axis from `from` s. */
  tilt?: { from: number; deg: number };
}

/** A run as the page's take records it: a float32 pose and a contact mask per 2 ms step. */
function record(r: Run): RunRecord {
  const n = CHARACTER.bodies.length;
  const flights = r.flights ?? [];
  const pose = (k: number) => {
    const t = k * DT;
    let y = 0.1, yaw = -90; // nose (local +X) down the run
    for (const f of flights) {
      const s = Math.min(Math.max(t - f.from, 0), f.to - f.from);
      y += (G * (f.to - f.from) / 2) * s - (G * s * s) / 2;
      yaw += (f.spin ?? 0) * (s / (f.to - f.from));
    }
    const pos: V3 = [r.x?.(t) ?? 0, y, 10 * t];
    const board = axisAngle([0, 1, 0], yaw * RAD);
    const quats: Q[] = CHARACTER.bodies.map(() => board);
    const places: V3[] = CHARACTER.bodies.map(() => plus(pos, [0, 0.9, 0]));
    places[I('board')] = pos;
    if (r.tilt && t >= r.tilt.from) quats[I('torso')] = mul(board, axisAngle([1, 0, 0], r.tilt.deg * RAD));
    // Hands 1 m above the board unless placed; the hand's point is the forearm's [0, -0.17, 0].
    for (const f of ['forearm_l', 'forearm_r']) places[I(f)] = plus(pos, [0, 1.17, 0]);
    const g = r.grab;
    if (g && k >= step(g.from) && k < step(g.to)) places[I(g.forearm)] = plus(plus(pos, rot(board, g.at)), rot(board, [0, 0.17, 0]));
    const out = new Float32Array(n * 7);
    for (let b = 0; b < n; b++) out.set([...places[b], ...quats[b]], b * 7);
    return out;
  };
  const touching = (k: number) => {
    let m = flights.some((f) => k > step(f.from) && k < step(f.to)) ? 0 : bit('board');
    for (const c of r.touches ?? []) if (k >= step(c.from) && k < step(c.to)) m |= bit(c.body);
    return m;
  };
  return { dt: DT, steps: step(r.seconds), bodyCount: n, pose, stride: 7, touching };
}

const judge = (r: Run, gates: Gate[] = THREE) => ride.judge(bundleWith(gates), record(r), undefined)!;
const TOE: V3 = [-0.1, 0.02, 0.17]; // between the bindings, just off the toe edge

describe('the ride judge', () => {
  it('reads a straight glide through every gate', () => {
    const v = judge({ seconds: 3.5 });
    expect(v).toMatchObject({ code: 'ride', name: 'ride', summary: '3/3 gates, no jumps', gatesPassed: 3, gatesMissed: 0, jumps: [], best: null, fall: null });
    expect(v.gates!.map((g) => g.result)).toEqual(['passed', 'passed', 'passed']);
    v.gates!.forEach((g, i) => expect(g.t).toBeCloseTo(i + 1, 6));
    expect(v.time).toBeCloseTo(3.5, 9);
    expect(v.topSpeed).toBeCloseTo(10, 4);
    expect(v.distance).toBeCloseTo(35, 3);
    expect(ride.view(v)).toEqual({ good: true, details: ['3/3 gates passed', 'no jumps', 'no fall', '3.5 s, 35 m, top speed 36 km/h'] });
  });

  it('misses a gate ridden outside a pole and skips one whose line it never crossed', () => {
    // The third gate's line runs down the run, beside it; the fifth's, off to the side, is crossed
    // just before the fourth is passed: only the gate watched (the next) counts a line crossed
    // outside its poles, so the fifth is left behind, not reached.
    const gates = [across(10), across(20), { left: [5, 0, 25], right: [5, 0, 28] } as Gate, across(30), { left: [11, 0, 29.5], right: [8, 0, 29.5] } as Gate];
    // A swerve to x = 2.5 at the second gate: 1 m beyond its left pole.
    const v = judge({ seconds: 3.5, x: (t) => 2.5 * Math.exp(-(((t - 2) / 0.3) ** 2)) }, gates);
    expect(v.gates!.map((g) => g.result)).toEqual(['passed', 'missed', 'skipped', 'passed', null]);
    expect(v.gates![1].t).toBeCloseTo(2, 6);
    expect(v.gates![2].t).toBeCloseTo(3, 6); // skipped when the fourth was passed
    expect(v.gates![4].t).toBeNull();
    expect(v).toMatchObject({ gatesPassed: 2, gatesMissed: 2, summary: '2/5 gates, no jumps', fall: null });
    expect(ride.view(v).details[0]).toBe('2/5 gates passed; 2 missed, 3 skipped');
    // Without a course: no gates at all.
    const bare = ride.judge({ ...bundleWith(THREE), scene: { ...bundleWith(THREE).scene, course: undefined } }, record({ seconds: 1 }), undefined)!;
    expect(bare).toMatchObject({ gates: null, summary: 'no jumps' });
  });

  it('names a clockwise 360 with the rear hand on the toe edge a backside 360 indy', () => {
    const v = judge({ seconds: 3.5, flights: [{ from: 1, to: 2, spin: -360 }], grab: { forearm: 'forearm_r', at: TOE, from: 1.2, to: 1.8 } });
    expect(v).toMatchObject({ code: 'bs360-indy', name: 'backside 360 indy', summary: '3/3 gates, 1 jump: bs360 indy 1.0 s', best: 0, fall: null, gatesPassed: 3 });
    const j = v.jumps[0];
    expect(j).toMatchObject({ spinDeg: 360, direction: 'backside', landing: 'riding away', code: 'bs360-indy', name: 'backside 360 indy' });
    expect(j.grab).toMatchObject({ hand: 'rear', side: 'right', zone: 'toe', name: 'indy' });
    expect(j.grab!.start).toBeCloseTo(1.2, 9);
    expect(j.grab!.holdTime).toBeCloseTo(0.6, 9);
    expect(j.takeoffTime).toBeCloseTo(1, 9);
    expect(j.touchdownTime).toBeCloseTo(2, 9);
    expect(j.airtime).toBeCloseTo(1, 9);
    expect(j.height).toBeCloseTo(G / 8, 5); // the parabola's peak: g T^2 / 8
    expect(j.spinExactDeg).toBeCloseTo(-360, 3);
    expect(ride.view(v).details[1]).toBe('1.0 s: backside 360 indy, 1.00 s, 1.23 m, 360° backside, indy (rear hand on the toe) 0.60 s, riding away');
    // Counter-clockwise, ungrabbed: a frontside 180.
    expect(judge({ seconds: 3.5, flights: [{ from: 1, to: 2, spin: 180 }] })).toMatchObject({ code: 'fs180', name: 'frontside 180' });
  });

  it('ranks a landed straight air above a 360 that fell, and reports the fall', () => {
    const v = judge({
      seconds: 4,
      flights: [{ from: 1, to: 1.5 }, { from: 2, to: 3, spin: -360 }],
      touches: [{ body: 'pelvis', from: 0.5, to: 0.6 }, { body: 'torso', from: 3, to: 4 }], // the first: settling, before 1 s
    });
    expect(v.jumps.map((j) => [j.code, j.landing])).toEqual([['bs0', 'riding away'], ['bs360', 'fall']]);
    expect(v).toMatchObject({ code: 'bs0', name: 'backside straight air', best: 0, fall: { t: 3, body: 'torso' } });
    expect(v.summary).toBe('3/3 gates, 2 jumps: bs0 0.5 s, bs360 1.0 s; fell at 3.0 s');
    expect(ride.view(v).good).toBe(false);
  });

  it('does not call a touchdown less than a second before the record ends riding away: it is down too late to judge', () => {
    const late = judge({ seconds: 3.5, flights: [{ from: 2, to: 3 }] });
    expect(late.jumps.map((j) => [j.code, j.landing])).toEqual([['bs0', null]]);
    expect(ride.view(late).details.some((d) => d.endsWith('down too late to judge the landing'))).toBe(true);
    // A fall in what there is of the second is still a fall; a full second ridden is riding away.
    expect(judge({ seconds: 3.5, flights: [{ from: 2, to: 3 }], touches: [{ body: 'torso', from: 3.2, to: 3.5 }] }).jumps[0].landing).toBe('fall');
    expect(judge({ seconds: 4.1, flights: [{ from: 2, to: 3 }] }).jumps[0].landing).toBe('riding away');
  });

  it('finds a fall: the first body but the board on the snow after the first second', () => {
    const v = judge({ seconds: 3.5, touches: [{ body: 'pelvis', from: 0.5, to: 0.6 }, { body: 'torso', from: 2.5, to: 3.5 }], tilt: { from: 2.5, deg: 90 } });
    expect(v).toMatchObject({ code: 'ride', fall: { t: 2.5, body: 'torso' }, summary: '3/3 gates, no jumps; fell at 2.5 s' });
    expect(ride.view(v)).toMatchObject({ good: false, details: expect.arrayContaining(['fell at 2.5 s (torso on the snow)']) });
    expect(ride.toJson(v)).toMatchObject({ code: 'ride', fall: { t: 2.5, body: 'torso', distance: 25 }, gatesPassed: 3, time: 3.5 });
  });

  it('scores runs to race: gates first, then landed jumps, then the distance before a fall', () => {
    const score = ride.raceScore!;
    const clean = judge({ seconds: 3.5 });
    const fell = judge({ seconds: 3.5, touches: [{ body: 'torso', from: 2.5, to: 3.5 }], tilt: { from: 2.5, deg: 90 } });
    // Pelvis at 10 m/s: the fallen run counts the 25 m it rode before the fall, not its whole path.
    expect(fell.fall!.distance).toBeCloseTo(25, 0);
    expect(score(clean)).toBeGreaterThan(score(fell));
    const fewerGates = { ...clean, gatesPassed: clean.gatesPassed - 1, distance: clean.distance * 10 };
    expect(score(fell)).toBeGreaterThan(score(fewerGates));
    const jumped = judge({ seconds: 3.5, flights: [{ from: 1, to: 1.5 }], touches: [{ body: 'torso', from: 3, to: 3.5 }], tilt: { from: 3, deg: 90 } });
    expect(jumped.jumps[0].landing).toBe('riding away');
    expect(score(jumped)).toBeGreaterThan(score({ ...clean, fall: null, distance: 9000 }));
  });

  it('reads the codes it writes for the gallery, and has no timing cost', () => {
    expect(sportById('ride')).toBe(ride);
    expect(ride.readCode('ride')).toEqual({ code: 'ride', title: 'ride', group: 'Snowboard (gamepad)', sortKey: '4-ride' });
    expect(ride.readCode('bs360')).toMatchObject({ title: 'backside 360', group: 'Snowboard (gamepad)', sortKey: '403600bs360' });
    expect(ride.readCode('fs180-frontside-grab')).toMatchObject({ title: 'frontside 180 grab', sortKey: '401801fs180-frontside-grab' });
    for (const bad of ['fs180-indy', 'bs370', '101B', 'rides']) expect(ride.readCode(bad), bad).toBeUndefined();
    expect(ride.timingCost(undefined as never)).toBeNull();
  });
});

describe('the ride HUD', () => {
  /** The readout driven a frame (8 steps) at a time to `to`, as the worker does. */
  const readout = () => ride.liveReadout!(bundleWith(THREE));
  const drive = (hud: ReturnType<typeof readout>, rec: RunRecord, from: number, to: number) => {
    for (let s = from; s < to; s += 8) hud.update(rec, s);
    hud.update(rec, to);
    return hud.read().map((h) => `${h.label} ${h.value}`);
  };

  it('shows speed, the current or last flight, gates and time, and starts over behind', () => {
    const rec = record({ seconds: 3.5, flights: [{ from: 1, to: 2, spin: -360 }], grab: { forearm: 'forearm_r', at: TOE, from: 1.2, to: 1.8 } });
    const hud = readout();
    const lines = hud.read();
    expect(drive(hud, rec, 0, 400)).toEqual(['speed 36 km/h', 'airtime –', 'spin –', 'last trick –', 'gates 0/0 of 3', 'time 0.8 s']);
    // In the air 0.76 s, turned 273.6°: no trick yet, it is still flying.
    expect(drive(hud, rec, 400, 880)).toEqual([expect.stringMatching(/^speed /), 'airtime 0.76 s', 'spin 274°', 'last trick –', 'gates 1/0 of 3', 'time 1.8 s']);
    // Down: named as the verdict names it, less the grab (the verdict's "backside 360 indy").
    expect(drive(hud, rec, 880, rec.steps)).toEqual(['speed 36 km/h', 'airtime 1.00 s', 'spin 360°', 'last trick backside 360', 'gates 3/0 of 3', 'time 3.5 s']);
    expect(hud.read()).toBe(lines); // one array, reused
    hud.update(rec, 400);
    expect(hud.read().map((h) => h.value)).toEqual(['36 km/h', '–', '–', '–', '0/0 of 3', '0.8 s']);
  });

  it('adds the fall, and counts the gates as the verdict does', () => {
    const run: Run = { seconds: 3.5, x: (t) => 2.5 * Math.exp(-(((t - 2) / 0.3) ** 2)), touches: [{ body: 'torso', from: 2.5, to: 3.5 }] };
    const rec = record(run);
    const hud = readout();
    expect(drive(hud, rec, 0, 1000)).toHaveLength(6);
    expect(drive(hud, rec, 1000, rec.steps)).toEqual(['speed 36 km/h', 'airtime –', 'spin –', 'last trick –', 'gates 2/1 of 3', 'time 3.5 s', 'fallen 2.5 s, torso']);
    expect(judge(run)).toMatchObject({ gatesPassed: 2, gatesMissed: 1, fall: { t: 2.5, body: 'torso' } });
    hud.update(rec, 0);
    expect(hud.read()).toHaveLength(6);
  });
});

describe('the ride judge on the simulator', () => {
  it('the crouched rider on the flags course rides 10 s without falling, the same on the take and the CLI', async () => {
    const scene = parseScene('scenes/ride-flags.json', readModel('scenes/ride-flags.json'));
    const character = parseCharacter(scene.character, readModel(scene.character));
    checkSceneAgainstCharacter('scenes/ride-flags.json', scene, character);
    const bundle: SceneBundle = { scene, character, palette: parsePalette(scene.palette, readModel(scene.palette), character) };
    const events = [{ t: 0, action: 'crouch', x: 0.5, y: 0.5 }];

    const core = await newCore(bundle);
    const take = new Take(core, Math.round(10 / core.dt));
    take.rewind(events, true);
    const hud = ride.liveReadout!(bundle);
    while (!take.finished) {
      take.advance(8);
      hud.update(take.record(), take.length);
    }
    const v = judgeTake(take) as RideVerdict;
    expect(v.fall).toBeNull();
    expect(v.time).toBeCloseTo(10, 9);
    expect(v.distance).toBeGreaterThan(20); // it rode off down the run
    expect(hud.read().map((h) => h.label)).not.toContain('fallen');
    expect(hud.read().find((h) => h.label === 'time')!.value).toBe('10.0 s');

    const cli = judgeRun(bundle, runMotion(await newCore(bundle), { scene: scene.id, name: 'crouch', duration: 10, events }, { trajectory: true }));
    expect(cli).toEqual(v);
  }, 60_000);
});
