// The half-pipe judge on hand-made hits: a board flying a parabola above the coping while it yaws,
// hands placed on board zones, contact masks written here, so its reading of half-pipe naming
// (research notes 3.2-3.3) is checked independently of the simulator.
import { describe, expect, it } from 'vitest';
import type { RecordSample } from '../web/src/sports/record';
import {
  HALFPIPE_STUNTS, halfpipeName, judgeHalfpipe, landingMisalignmentDeg, parseHalfpipeCode, showsStunt,
  type HalfpipeInfo, type HalfpipeVerdict,
} from '../web/src/sports/halfpipe/halfpipeJudge';
import { axisAngle, mul, plus, rot, type Q, type V3 } from './quaternions';

const DEG = Math.PI / 180;

// The diver's 13 bodies and the board, by name as the character file lists them.
const NAMES = ['pelvis', 'torso', 'head', 'upper_arm_l', 'upper_arm_r', 'forearm_l', 'forearm_r', 'thigh_l', 'thigh_r', 'shank_l', 'shank_r', 'foot_l', 'foot_r', 'board'];
const I = (n: string) => NAMES.indexOf(n);
const BODY = {
  board: I('board'), pelvis: I('pelvis'), torso: I('torso'), head: I('head'), forearmL: I('forearm_l'), forearmR: I('forearm_r'),
  thighL: I('thigh_l'), thighR: I('thigh_r'), shankL: I('shank_l'), shankR: I('shank_r'), upperArmL: I('upper_arm_l'), upperArmR: I('upper_arm_r'),
};
const bit = (n: string) => 1 << I(n);

// The pipe runs down +z; looking downhill, the left wall is toward +x. The coping falls 0.2 m per
// metre down the pipe.
const copingY = (_x: number, z: number) => 3 - 0.2 * z;
const info = (stance: 'regular' | 'goofy'): HalfpipeInfo => ({ body: BODY, stance, copingY, downhill: [0, 0, 1] });

const G = 9.81;
// Take-off 0.3 m below the coping at z = 0, 1 m/s down the pipe, rising so that the height above
// the (falling) coping peaks 0.8 s later, on a sample: h(s) = -0.3 + 0.8 G s - G s^2 / 2, peak
// -0.3 + 0.32 G = 2.8392 m, back to -0.3 at s = 1.6 s.
const VZ = 1, VY = 0.8 * G - 0.2 * VZ, Y0 = 3 - 0.3;
const PEAK = -0.3 + 0.32 * G;

interface Hit {
  /** Yaw about +y turned linearly through the flight, degrees (positive counter-clockwise from above). */
  spin?: number;
  /** The wall: 'left' (toward +x looking downhill) or 'right'; 'flat' takes off from a flat board. */
  wall?: 'left' | 'right' | 'flat';
  /** The board's roll on the wall, rolled back to flat by mid-flight unless `stayOnWall`. */
  stayOnWall?: boolean;
  /** Samples in the air (k from take-off); 160 = 1.6 s. */
  airSamples?: number;
  /** Where the flight peaks, relative to the parabola: shift every height by this. */
  lift?: number;
  /** Hands placed on the board, in the board's frame, for air samples [from, to). */
  hands?: { forearm: 'forearm_l' | 'forearm_r'; at: V3; from: number; to: number }[];
  /** Bodies also touching after touchdown, for samples [from, to) after it. */
  landingTouches?: { bodies: string[]; from: number; to: number }[];
  /** The board's roll about its long axis after touchdown, degrees (positive: toe edge down),
   *  reached linearly over `over` samples. */
  landingRoll?: { deg: number; over: number };
  /** The torso tilted against the board after touchdown, degrees. */
  torsoTilt?: number;
  /** Samples after touchdown (default 120). */
  after?: number;
}

const PRE = 50; // samples on the wall before take-off

/** A run: 0.5 s riding up the wall, the flight, then `after` samples on the snow. */
function hit(h: Hit): RecordSample[] {
  const air = h.airSamples ?? 160;
  const after = h.after ?? 120;
  const wallRoll = h.wall === 'flat' ? 0 : h.wall === 'left' ? 60 : -60;
  const out: RecordSample[] = [];
  for (let k = 0; k <= PRE + air + after; k++) {
    const t = k * 0.01;
    const s = (k - PRE) * 0.01; // time since take-off
    const inAir = k > PRE && k < PRE + air;
    const sf = Math.min(s, air * 0.01); // the parabola up to touchdown
    const pos: V3 = [0, Y0 + VY * sf - (G * sf * sf) / 2 + (h.lift ?? 0), VZ * sf];
    if (s > air * 0.01) pos[2] += VZ * (s - air * 0.01);
    const u = Math.min(1, Math.max(0, s / (air * 0.01)));
    const yaw = (h.spin ?? 0) * u;
    const roll = h.stayOnWall ? wallRoll : wallRoll * Math.max(0, 1 - 2 * u);
    const landed = k - PRE - air; // samples since touchdown
    const lr = h.landingRoll && landed > 0 ? h.landingRoll.deg * Math.min(1, landed / h.landingRoll.over) : 0;
    // The board: nose (local +x) down the pipe, rolled about its long axis, yawed about +y.
    const board = mul(mul(axisAngle([0, 1, 0], yaw * DEG), axisAngle([0, 1, 0], -90 * DEG)), axisAngle([1, 0, 0], (roll + lr) * DEG));
    const torso = landed >= 0 && h.torsoTilt ? mul(board, axisAngle([1, 0, 0], h.torsoTilt * DEG)) : board;
    const quats: Q[] = NAMES.map((n) => (n === 'torso' ? torso : board));
    const places: V3[] = NAMES.map(() => pos);
    // Hands away from the board unless placed: 1 m above it, over the bindings.
    for (const [f, x] of [['forearm_l', 0.2], ['forearm_r', -0.2]] as const) places[I(f)] = plus(pos, plus(rot(board, [x, 1, 0]), [0, 0.17, 0]));
    for (const p of h.hands ?? []) {
      if (k - PRE >= p.from && k - PRE < p.to) {
        // The hand's point is the forearm's [0, -0.17, 0]; the forearm is turned as the board.
        quats[I(p.forearm)] = board;
        places[I(p.forearm)] = plus(plus(pos, rot(board, p.at)), rot(board, [0, 0.17, 0]));
      }
    }
    let touching = inAir ? 0 : bit('board');
    for (const l of h.landingTouches ?? []) if (landed >= l.from && landed < l.to) for (const b of l.bodies) touching |= bit(b);
    const bodies = new Float32Array(NAMES.length * 7);
    NAMES.forEach((_, i) => bodies.set([...places[i], ...quats[i]], i * 7));
    out.push({ t, bodies, touching });
  }
  return out;
}

const judge = (h: Hit, stance: 'regular' | 'goofy' = 'regular') => judgeHalfpipe(hit(h), info(stance))!;
// Grabs over air samples [40, 100): 0.6 s.
const grabbed = (forearm: 'forearm_l' | 'forearm_r', at: V3, h: Hit = {}, stance: 'regular' | 'goofy' = 'regular') =>
  judge({ wall: 'left', ...h, hands: [{ forearm, at, from: 40, to: 100 }] }, stance);
const TOE: V3 = [0.1, 0.02, 0.125 + 0.05], HEEL: V3 = [-0.1, 0.02, -0.125 - 0.05], PLUS_END: V3 = [0.7, 0.05, 0], MINUS_END: V3 = [-0.7, 0.05, 0];

describe('the half-pipe judge', () => {
  it('reads a clockwise 360 as backside for a regular rider and the same motion as frontside for goofy', () => {
    const r = judge({ spin: -360, wall: 'left' });
    expect(r.code).toBe('bs360');
    expect(r.name).toBe('backside 360');
    expect(r.direction).toBe('backside');
    expect(r.spinDeg).toBe(360);
    expect(r.spinExactDeg).toBeCloseTo(-360, 3);
    expect(r.grab).toBeNull();
    expect(r.wall).toBe('backside'); // regular: the left wall looking downhill
    expect(r.alleyOop).toBe(false);
    const g = judge({ spin: -360, wall: 'left' }, 'goofy');
    expect(g.code).toBe('fs360');
    expect(g.direction).toBe('frontside');
    expect(g.wall).toBe('frontside'); // goofy: the left wall is the frontside one
    // Counter-clockwise: frontside for regular, backside for goofy.
    expect(judge({ spin: 360, wall: 'right' }).code).toBe('fs360');
    expect(judge({ spin: 360, wall: 'right' }, 'goofy').code).toBe('bs360');
    // A backside spin off the frontside wall: an alley-oop.
    const oop = judge({ spin: -360, wall: 'right' });
    expect(oop.code).toBe('bs360');
    expect(oop.wall).toBe('frontside');
    expect(oop.alleyOop).toBe(true);
    expect(oop.summary).toContain('alley-oop backside 360');
  });

  it('rounds the spin to the nearest 180 and keeps the exact value', () => {
    const cases: [number, number, string][] = [[-170, 180, 'bs180'], [-250, 180, 'bs180'], [-290, 360, 'bs360'], [-80, 0, 'bs0'], [-540, 540, 'bs540'], [200, 180, 'fs180'], [-720, 720, 'bs720']];
    for (const [spin, rounded, code] of cases) {
      const v = judge({ spin, wall: 'left' });
      expect(v.spinDeg, `${spin}`).toBe(rounded);
      expect(v.spinExactDeg, `${spin}`).toBeCloseTo(spin, 3);
      expect(v.code, `${spin}`).toBe(code);
    }
  });

  it('gives a hit without spin the wall\'s direction', () => {
    const left = judge({ wall: 'left' });
    expect(left.code).toBe('bs0');
    expect(left.name).toBe('backside straight air');
    expect(judge({ wall: 'right' }).code).toBe('fs0');
    expect(judge({ wall: 'right' }, 'goofy').code).toBe('bs0');
    // A small counter-clockwise yaw does not make a backside-wall hit frontside.
    expect(judge({ wall: 'left', spin: 60 }).direction).toBe('backside');
  });

  it('names each grab by hand, zone and stance, and times its hold', () => {
    // Regular: forearm_l is the front hand, the nose is local +x.
    const cases: [string, 'forearm_l' | 'forearm_r', V3, Hit, 'regular' | 'goofy', string, string, string][] = [
      ['indy', 'forearm_r', TOE, { wall: 'left' }, 'regular', 'rear', 'toe', 'bs0-indy'],
      ['frontside grab', 'forearm_r', TOE, { wall: 'right' }, 'regular', 'rear', 'toe', 'fs0-frontside-grab'],
      ['mute', 'forearm_l', TOE, { wall: 'right' }, 'regular', 'front', 'toe', 'fs0-mute'],
      ['melon', 'forearm_l', HEEL, { wall: 'left' }, 'regular', 'front', 'heel', 'bs0-melon'],
      ['stalefish', 'forearm_r', HEEL, { wall: 'left' }, 'regular', 'rear', 'heel', 'bs0-stalefish'],
      ['nose grab', 'forearm_l', PLUS_END, { wall: 'left' }, 'regular', 'front', 'nose', 'bs0-nose-grab'],
      ['tail grab', 'forearm_r', MINUS_END, { wall: 'left' }, 'regular', 'rear', 'tail', 'bs0-tail-grab'],
      // Goofy: forearm_r is the front hand, the nose is local -x.
      ['melon', 'forearm_r', HEEL, { wall: 'right' }, 'goofy', 'front', 'heel', 'bs0-melon'],
      ['stalefish', 'forearm_l', HEEL, { wall: 'right' }, 'goofy', 'rear', 'heel', 'bs0-stalefish'],
      ['indy', 'forearm_l', TOE, { wall: 'right' }, 'goofy', 'rear', 'toe', 'bs0-indy'],
      ['tail grab', 'forearm_l', PLUS_END, { wall: 'right' }, 'goofy', 'rear', 'tail', 'bs0-tail-grab'],
      ['nose grab', 'forearm_r', MINUS_END, { wall: 'right' }, 'goofy', 'front', 'nose', 'bs0-nose-grab'],
      // A spinning one: the indy follows the spin's direction.
      ['indy', 'forearm_r', TOE, { wall: 'right', spin: -360 }, 'regular', 'rear', 'toe', 'bs360-indy'],
      ['frontside grab', 'forearm_r', TOE, { wall: 'left', spin: 180 }, 'regular', 'rear', 'toe', 'fs180-frontside-grab'],
    ];
    for (const [name, forearm, at, h, stance, hand, zone, code] of cases) {
      const v = grabbed(forearm, at, h, stance);
      const label = `${name} ${stance} ${forearm}`;
      expect(v.grab?.name, label).toBe(name);
      expect(v.grab?.hand, label).toBe(hand);
      expect(v.grab?.zone, label).toBe(zone);
      expect(v.grab?.side, label).toBe(forearm === 'forearm_l' ? 'left' : 'right');
      expect(v.grab?.holdTime, label).toBeCloseTo(0.6, 6);
      expect(v.grab?.start, label).toBeCloseTo(0.5 + 0.4, 6);
      expect(v.code, label).toBe(code);
    }
    expect(grabbed('forearm_r', TOE, { spin: -360 }).name).toBe('backside 360 indy');
    expect(grabbed('forearm_l', TOE, { wall: 'right' }).name).toBe('frontside mute');
    expect(grabbed('forearm_r', TOE, { wall: 'right' }).name).toBe('frontside grab');
    expect(grabbed('forearm_r', TOE, { wall: 'left', spin: 180 }).name).toBe('frontside 180 grab');
    expect(grabbed('forearm_r', TOE, { spin: -360 }).summary).toBe('bs360-indy (backside 360 indy), 2.84 m above the coping, 1.60 s in the air, indy held 0.60 s, riding away');
  });

  it('needs the hand within 0.12 m of a zone: 0.2 m away, or outside the bindings, is no grab', () => {
    expect(grabbed('forearm_r', [0.1, 0, 0.125 + 0.11]).grab?.name).toBe('indy');
    expect(grabbed('forearm_r', [0.1, 0, 0.125 + 0.2]).grab).toBeNull();
    expect(grabbed('forearm_r', [0.1, 0.2, 0.125]).grab).toBeNull(); // 0.2 m above the edge
    expect(grabbed('forearm_l', [0.1, 0, -0.125 - 0.2]).grab).toBeNull();
    // The toe edge beyond the bindings (|x| > 0.25 + 0.12) and short of the nose (x < 0.55 - 0.12).
    expect(grabbed('forearm_r', [0.4, 0, 0.125]).grab).toBeNull();
    expect(grabbed('forearm_r', [0.36, 0, 0.125]).grab?.name).toBe('indy');
    expect(grabbed('forearm_l', [0.5, 0.05, 0]).grab?.name).toBe('nose grab');
    expect(grabbed('forearm_l', [0.42, 0.05, 0]).grab).toBeNull();
    expect(grabbed('forearm_l', [0.775 + 0.2, 0, 0]).grab).toBeNull();
  });

  it('reports the longest grab, and only in the air', () => {
    const v = judge({
      wall: 'left',
      hands: [
        { forearm: 'forearm_l', at: HEEL, from: 10, to: 40 }, // melon 0.3 s
        { forearm: 'forearm_r', at: TOE, from: 60, to: 110 }, // indy 0.5 s
        { forearm: 'forearm_l', at: HEEL, from: 120, to: 150 }, // melon again, 0.3 s
      ],
    });
    expect(v.grab?.name).toBe('indy');
    expect(v.grab?.holdTime).toBeCloseTo(0.5, 6);
    // A hand on the board while it is still on the wall, or after touchdown, is no grab.
    expect(judge({ wall: 'left', hands: [{ forearm: 'forearm_r', at: TOE, from: -40, to: 1 }] }).grab).toBeNull();
    expect(judge({ wall: 'left', hands: [{ forearm: 'forearm_r', at: TOE, from: 160, to: 200 }] }).grab).toBeNull();
    // Through take-off: only the air samples count (1 .. 9).
    expect(judge({ wall: 'left', hands: [{ forearm: 'forearm_r', at: TOE, from: -20, to: 10 }] }).grab?.holdTime).toBeCloseTo(0.09, 6);
  });

  it('measures amplitude above the coping and the airtime against the parabola', () => {
    const v = judge({ wall: 'left' });
    expect(v.amplitude).toBeCloseTo(PEAK, 4); // 2.8392 m
    expect(v.airtime).toBeCloseTo(1.6, 6);
    expect(v.takeoffTime).toBeCloseTo(0.5, 6);
    expect(v.touchdownTime).toBeCloseTo(2.1, 6);
    const short = judge({ wall: 'left', airSamples: 100 });
    expect(short.airtime).toBeCloseTo(1, 6);
    expect(short.amplitude).toBeCloseTo(PEAK, 4);
    const low = judge({ wall: 'left', lift: -2.5 });
    expect(low.amplitude).toBeCloseTo(PEAK - 2.5, 4);
  });

  it('tells riding away from a hand drag and a fall, with the edge the board tipped over', () => {
    expect(judge({ wall: 'left' }).landing).toBe('riding away');
    const drag = judge({ wall: 'left', landingTouches: [{ bodies: ['forearm_l'], from: 5, to: 25 }] });
    expect(drag.landing).toBe('hand drag');
    expect(judge({ wall: 'left', landingTouches: [{ bodies: ['upper_arm_r'], from: 5, to: 25 }] }).landing).toBe('hand drag');
    const bodyDown = judge({ wall: 'left', landingTouches: [{ bodies: ['pelvis'], from: 30, to: 120 }] });
    expect(bodyDown.landing).toBe('fall');
    expect(bodyDown.caughtEdge).toBeNull();
    // A hand drag with the torso down too is a fall.
    expect(judge({ wall: 'left', landingTouches: [{ bodies: ['forearm_r', 'torso'], from: 5, to: 25 }] }).landing).toBe('fall');
    // The board rolls 40° onto its toe edge over 0.2 s, then the rider goes down.
    const toe = judge({ wall: 'left', landingRoll: { deg: 40, over: 20 }, landingTouches: [{ bodies: ['pelvis', 'torso', 'forearm_l'], from: 25, to: 120 }] });
    expect(toe.landing).toBe('fall');
    expect(toe.caughtEdge).toBe('toe');
    expect(toe.landingRollDeg!).toBeCloseTo(40, 2);
    expect(toe.summary).toContain('fall over the toe edge');
    const heel = judge({ wall: 'left', landingRoll: { deg: -40, over: 20 }, landingTouches: [{ bodies: ['head'], from: 25, to: 120 }] });
    expect(heel.landing).toBe('fall');
    expect(heel.caughtEdge).toBe('heel');
    expect(heel.landingRollDeg!).toBeCloseTo(-40, 2);
    // A roll the rider rides out is no fall; a small roll before a fall names no edge.
    expect(judge({ wall: 'left', landingRoll: { deg: 40, over: 20 } }).landing).toBe('riding away');
    expect(judge({ wall: 'left', landingRoll: { deg: 10, over: 20 }, landingTouches: [{ bodies: ['head'], from: 25, to: 120 }] }).caughtEdge).toBeNull();
    // Past the second after touchdown, touches are not the landing's.
    expect(judge({ wall: 'left', landingTouches: [{ bodies: ['pelvis'], from: 105, to: 120 }] }).landing).toBe('riding away');
    expect(judge({ wall: 'left', landingTouches: [{ bodies: ['pelvis'], from: 95, to: 120 }] }).landing).toBe('fall');
  });

  it('does not call a touchdown riding away before its window has passed: the run must go on 1 s', () => {
    expect(judge({ wall: 'left', after: 100 }).landing).toBe('riding away');
    const late = judge({ wall: 'left', after: 40 });
    expect(late.touchdownTime).not.toBeNull();
    expect(late.landing).toBeNull();
    expect(late.summary).toMatch(/down too late to judge the landing/);
    // A fault inside the part that was seen is a fall all the same.
    expect(judge({ wall: 'left', after: 40, torsoTilt: 70 }).landing).toBe('fall');
  });

  it('calls a landing that tumbles off the wall with the board a fall, not riding away', () => {
    const samples = hit({ wall: 'left' });
    const v = judgeHalfpipe(samples, info('regular'))!;
    expect(v.landing).toBe('riding away');
    const td = samples.findIndex((x) => x.t >= v.touchdownTime! - 1e-9);
    // 0.1 s after touchdown the board is off the snow again, touching nothing, with the whole rider
    // (torso and board together, so square to each other) turned upside down: a tumble.
    const flip = [1, 0, 0, 0]; // 180° about x
    const turned = (x: (typeof samples)[number]) => {
      const bodies = new Float32Array(x.bodies);
      for (let b = 0; b < bodies.length / 7; b++) bodies.set(flip, b * 7 + 3);
      return { ...x, bodies, touching: 0 };
    };
    const tumble = samples.map((x, k) => (k > td + 10 && k <= td + 40 ? turned(x) : x));
    expect(judgeHalfpipe(tumble, info('regular'))!.landing).toBe('fall');
    // Off the snow as briefly but upright (a bounce, or the next jump): still riding away.
    const bounce = samples.map((x, k) => (k > td + 10 && k <= td + 40 ? { ...x, touching: 0 } : x));
    expect(judgeHalfpipe(bounce, info('regular'))!.landing).toBe('riding away');
  });

  it('reads upright against the board: a torso 60° off it is a fall, square to a steep wall is not', () => {
    expect(judge({ wall: 'left', torsoTilt: 60 }).landing).toBe('fall');
    expect(judge({ wall: 'left', torsoTilt: 45 }).landing).toBe('riding away');
    expect(judge({ wall: 'left', torsoTilt: 60, landingTouches: [{ bodies: ['forearm_l'], from: 5, to: 25 }] }).landing).toBe('fall');
    // Landing on the wall, the board rolled 60° from level and the torso square to it.
    const onWall = judge({ wall: 'left', stayOnWall: true });
    expect(onWall.landing).toBe('riding away');
  });

  it('measures the touchdown misalignment, fakie counting as aligned', () => {
    // The board level at touchdown moving down the pipe (+z) and falling.
    expect(judge({ wall: 'left', spin: -360 }).touchdownMisalignmentDeg!).toBeCloseTo(0, 3);
    expect(judge({ wall: 'left', spin: -180 }).touchdownMisalignmentDeg!).toBeCloseTo(0, 3);
    expect(judge({ wall: 'left', spin: -45 }).touchdownMisalignmentDeg!).toBeCloseTo(45, 3);
    expect(judge({ wall: 'left', spin: 120 }).touchdownMisalignmentDeg!).toBeCloseTo(60, 3);
    expect(judge({ wall: 'left', spin: -270 }).touchdownMisalignmentDeg!).toBeCloseTo(90, 3);
    // Landing on the wall (board rolled 60°, long axis along the pipe) while falling fast: in the
    // board's plane the velocity is mostly across the board, which the horizontal reading misses.
    const vy = VY - G * 1.595; // the last 10 ms into touchdown
    const sideways = Math.acos(VZ / Math.sqrt(VZ * VZ + 0.75 * vy * vy)) / DEG; // ≈ 81.8°
    expect(judge({ wall: 'left', stayOnWall: true }).touchdownMisalignmentDeg!).toBeCloseTo(sideways, 2);
    // The helper: horizontal by default, else in the plane normal to the given normal.
    expect(landingMisalignmentDeg([1, 0, 0], [1, -5, 1])).toBeCloseTo(45, 6);
    expect(landingMisalignmentDeg([-1, 0, 0], [3, -5, 0])).toBeCloseTo(0, 6);
    expect(landingMisalignmentDeg([0, 0, 1], [0, -8, 1])).toBeCloseTo(0, 6);
    // On a vertical wall facing +x, a board lying along the pipe while falling straight down is sideways.
    expect(landingMisalignmentDeg([0, 0, 1], [0, -8, 0], [1, 0, 0])).toBeCloseTo(90, 6);
    expect(landingMisalignmentDeg([0, -1, 0], [0, -8, 0.1], [1, 0, 0])).toBeCloseTo(Math.atan(0.1 / 8) / DEG, 6);
  });

  it('finds no hit when the board never flies from a wall above the coping', () => {
    // The flight peaks 0.1 m below the coping.
    expect(judgeHalfpipe(hit({ wall: 'left', lift: -PEAK - 0.1 }), info('regular'))).toBeNull();
    // From a flat board: an air off the deck or the flat, not a wall.
    expect(judgeHalfpipe(hit({ wall: 'flat' }), info('regular'))).toBeNull();
    // Above the coping, but less than 0.3 s off the snow.
    expect(judgeHalfpipe(hit({ wall: 'left', airSamples: 29, lift: 2 }), info('regular'))).toBeNull();
    expect(judgeHalfpipe(hit({ wall: 'left', airSamples: 30, lift: 2 }), info('regular'))).not.toBeNull();
    // Never off the snow at all.
    const still = hit({ wall: 'left' }).map((s) => ({ ...s, touching: s.touching | bit('board') }));
    expect(judgeHalfpipe(still, info('regular'))).toBeNull();
  });

  it('judges the first hit that qualifies, and one the record ends in', () => {
    // A short hop off the wall first, then the real hit.
    const hop = hit({ wall: 'left', spin: 0 }).map((s, k) => (k >= 20 && k < 35 ? { ...s, touching: 0 } : s));
    const v = judgeHalfpipe(hop, info('regular'))!;
    expect(v.takeoffTime).toBeCloseTo(0.5, 6);
    // Two hits: the first is judged.
    const first = hit({ wall: 'left', spin: -360 });
    const second = hit({ wall: 'right', spin: 180 }).map((s) => ({ ...s, t: s.t + first.length * 0.01 }));
    expect(judgeHalfpipe([...first, ...second], info('regular'))!.code).toBe('bs360');
    // Cut in the air: no touchdown, no landing.
    const cut = judgeHalfpipe(hit({ wall: 'left', spin: -360 }).slice(0, PRE + 100), info('regular'))!;
    expect(cut.touchdownTime).toBeNull();
    expect(cut.landing).toBeNull();
    expect(cut.airtime).toBeCloseTo(0.99, 6);
    expect(cut.summary).toContain('still in the air');
  });

  it('maps the paper\'s four stunts to what the verdict must show', () => {
    const bs360: HalfpipeVerdict = judge({ wall: 'left', spin: -360 });
    const bs360indy = grabbed('forearm_r', TOE, { spin: -360 });
    const fs360 = judge({ wall: 'left', spin: 360 });
    const indy = grabbed('forearm_r', TOE, { wall: 'left' });
    const fsGrab = grabbed('forearm_r', TOE, { wall: 'right' });
    const melon = grabbed('forearm_l', HEEL, { wall: 'left' });
    const mute = grabbed('forearm_l', TOE, { wall: 'left' });
    const S = HALFPIPE_STUNTS;
    expect(showsStunt(bs360, S['back-360'])).toBe(true);
    expect(showsStunt(bs360, S['back-360-grab'])).toBe(false);
    expect(showsStunt(bs360indy, S['back-360-grab'])).toBe(true);
    expect(showsStunt(fs360, S['back-360'])).toBe(false);
    expect(showsStunt(indy, S['front-grab'])).toBe(true);
    expect(showsStunt(fsGrab, S['front-grab'])).toBe(true);
    expect(showsStunt(melon, S['front-grab'])).toBe(false);
    expect(showsStunt(melon, S['back-grab'])).toBe(true);
    expect(showsStunt(mute, S['back-grab'])).toBe(false);
    expect(showsStunt(mute, S['front-grab'])).toBe(false);
    expect(showsStunt(bs360indy, S['front-grab'])).toBe(false); // spun
    expect(Object.keys(S).sort()).toEqual(['back-360', 'back-360-grab', 'back-grab', 'front-grab']);
  });

  it('reads its codes back', () => {
    expect(parseHalfpipeCode('bs360-indy')).toEqual({ direction: 'backside', spinDeg: 360, grab: 'indy' });
    expect(parseHalfpipeCode('fs0-mute')).toEqual({ direction: 'frontside', spinDeg: 0, grab: 'mute' });
    expect(parseHalfpipeCode('fs540')).toEqual({ direction: 'frontside', spinDeg: 540, grab: null });
    expect(parseHalfpipeCode('fs0-indy')).toBeUndefined();
    expect(parseHalfpipeCode('bs0-frontside-grab')).toBeUndefined();
    expect(parseHalfpipeCode('bs270')).toBeUndefined();
    expect(parseHalfpipeCode('bs360-japan')).toBeUndefined();
    expect(parseHalfpipeCode('bLTL')).toBeUndefined();
    expect(halfpipeName('backside', 0, null)).toBe('backside straight air');
    expect(halfpipeName('frontside', 0, 'frontside grab')).toBe('frontside grab');
  });
});
