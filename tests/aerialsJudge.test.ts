// The aerials judge on hand-made jumps: rotations, twists, poses and contacts built here, so its
// reading of the code grammar (research notes 2.1-2.3) is checked independently of the simulator.
import { describe, expect, it } from 'vitest';
import { aerialsDD, judgeAerials, type AerialsBodies, type AerialsSample } from '../web/src/sports/aerials/aerialsJudge';

type Q = [number, number, number, number];
const axisAngle = (axis: [number, number, number], a: number): Q => [axis[0] * Math.sin(a / 2), axis[1] * Math.sin(a / 2), axis[2] * Math.sin(a / 2), Math.cos(a / 2)];
function mul(a: Q, b: Q): Q {
  const [ax, ay, az, aw] = a, [bx, by, bz, bw] = b;
  return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz];
}
const DEG = Math.PI / 180;
// pelvis, torso, head, thighs, shanks, skis, forearms, upper arms
const B: AerialsBodies = { pelvis: 0, torso: 1, head: 2, thighs: [3, 4], shanks: [5, 6], skis: [7, 8], forearms: [9, 10], upperArms: [11, 12] };

interface Jump {
  /** Per flip: position held through its middle, and its twist (deg). */
  flips: { hip?: number; knee?: number; twistDeg?: number }[];
  direction: 1 | -1; // + front, - back
  /** Bodies touching in the second after touchdown (the skis always do). */
  landingTouches?: number[];
  /** Torso tilt from upright at the end (deg). */
  endTilt?: number;
  /** The skis pitched against the body from touchdown on (deg): the torso comes down off their normal. */
  skiTilt?: number;
}

/** 0.3 s on the kicker, 0.8 s of flight per flip travelling along +z, then 1.2 s on the hill. */
function jump(j: Jump): AerialsSample[] {
  const out: AerialsSample[] = [];
  const flight = 0.8 * j.flips.length;
  for (let k = 0; k <= Math.round((0.3 + flight + 1.2) * 100); k++) {
    const t = k * 0.01;
    const u = Math.min(1, Math.max(0, (t - 0.3) / flight)); // share of the flight done
    const n = j.flips.length;
    const f = Math.min(n - 1, Math.floor(u * n));
    const inFlip = u * n - f;
    const flip = j.flips[f];
    // Twist turned so far: all of the earlier flips', and this one's share.
    let twist = 0;
    for (let i = 0; i < f; i++) twist += j.flips[i].twistDeg ?? 0;
    twist += (flip.twistDeg ?? 0) * (u >= 1 ? 1 : inFlip);
    const tilt = t > 0.3 + flight ? (j.endTilt ?? 0) * Math.min(1, (t - 0.3 - flight) / 0.5) : 0;
    const body = mul(mul(axisAngle([1, 0, 0], j.direction * u * 360 * n * DEG + tilt * DEG), axisAngle([0, 1, 0], twist * DEG)), [0, 0, 0, 1]);
    const held = u > 0 && u < 1 && inFlip > 0.2 && inFlip < 0.8 ? flip : {};
    const thigh = mul(body, axisAngle([-1, 0, 0], (held.hip ?? 0) * DEG));
    const shank = mul(thigh, axisAngle([1, 0, 0], (held.knee ?? 0) * DEG));
    const com: [number, number, number] = [0, 5 * u * (1 - u) * 4, 12 * u];
    const ski = t >= 0.3 + flight ? mul(shank, axisAngle([1, 0, 0], (j.skiTilt ?? 0) * DEG)) : shank;
    const qs: Q[] = [body, body, body, thigh, thigh, shank, shank, ski, ski, body, body, body, body];
    const flat: number[] = [];
    qs.forEach((q) => flat.push(...com, ...q));
    const airborne = t > 0.3 && t < 0.3 + flight;
    const touching = airborne ? [] : t <= 0.3 ? [7, 8] : [7, 8, ...(t < 0.3 + flight + 0.6 ? j.landingTouches ?? [] : [])];
    out.push({ t, bodies: flat, touching });
  }
  return out;
}
const judge = (j: Jump) => judgeAerials({ samples: jump(j), stride: 7, bodies: B })!;

describe('the aerials judge', () => {
  it('reads a back layout and a front tuck', () => {
    const bL = judge({ direction: -1, flips: [{}] });
    expect(bL.code).toBe('bL');
    expect(bL.name).toBe('back layout');
    expect(bL.dd).toBe(2.05);
    expect(bL.landing).toBe('landed');
    expect(bL.airtime).toBeCloseTo(0.8, 1);
    const fT = judge({ direction: 1, flips: [{ hip: 120, knee: 120 }] });
    expect(fT.code).toBe('fT');
    expect(fT.dd).toBeUndefined(); // no published front values
    expect(fT.summary).toContain('no published DD');
  });

  it('gives each flip its own position: lay-tuck-lay and lay-lay-tuck are different jumps', () => {
    expect(judge({ direction: -1, flips: [{}, { hip: 120, knee: 120 }, {}] }).code).toBe('bLTL');
    expect(judge({ direction: -1, flips: [{}, {}, { hip: 120, knee: 120 }] }).code).toBe('bLLT');
    expect(judge({ direction: -1, flips: [{ hip: 120, knee: 10 }, { hip: 120, knee: 10 }] }).code).toBe('bPP');
    expect(judge({ direction: 1, flips: [{ hip: 120, knee: 120 }, { hip: 120, knee: 120 }, { hip: 120, knee: 120 }] }).code).toBe('fTTT');
  });

  it('lets a twist replace a flip\'s letter: full-full, a half, a double full', () => {
    const bFF = judge({ direction: -1, flips: [{ twistDeg: 360 }, { twistDeg: 360 }] });
    expect(bFF.code).toBe('bFF');
    expect(bFF.name).toBe('back full-full');
    // Each flip's twist, to within the 10 ms sample that straddles the boundary between flips.
    for (const f of bFF.flips) expect(Math.abs(f.twistDeg - 360)).toBeLessThan(10);
    expect(bFF.dd).toBe(3.15);
    expect(judge({ direction: -1, flips: [{ twistDeg: 180 }] }).code).toBe('bH');
    expect(judge({ direction: -1, flips: [{}, { twistDeg: 720 }] }).code).toBe('bLdF');
    expect(judge({ direction: 1, flips: [{ twistDeg: 360 }] }).code).toBe('fF');
  });

  it('rounds a flip\'s twist to the nearest half: 1½ twists (landing facing up the hill) is a rudy, not a full', () => {
    const rudy = judge({ direction: 1, flips: [{ twistDeg: 560 }] });
    expect(rudy.code).toBe('fRu');
    expect(rudy.name).toBe('front rudy');
    expect(judge({ direction: 1, flips: [{ twistDeg: 420 }] }).code).toBe('fF');
    expect(judge({ direction: -1, flips: [{ twistDeg: 540 }, {}] }).dd).toBeUndefined();
  });

  it('calls a touchdown far off the skis\' normal, or one that somersaults on over the skis, a fall', () => {
    const clean = judge({ direction: -1, flips: [{}] });
    expect(clean.landing).toBe('landed');
    expect(clean.touchdownTiltDeg!).toBeLessThan(1);
    const tilted = judge({ direction: -1, flips: [{}], skiTilt: 40 });
    expect(tilted.landing).toBe('landed');
    expect(tilted.touchdownTiltDeg!).toBeCloseTo(40, 0);
    expect(judge({ direction: -1, flips: [{}], skiTilt: 55 }).landing).toBe('fall');
    // A whole extra turn over the skis, ending upright on them: not a landing.
    const pivot = judge({ direction: -1, flips: [{}], endTilt: -360 });
    expect(pivot.landingTurnDeg!).toBeGreaterThan(300);
    expect(pivot.landing).toBe('fall');
    expect(judge({ direction: -1, flips: [{}], endTilt: -60 }).landing).toBe('landed');
  });

  it('tells a landing from a hand drag, a back slap and a fall', () => {
    expect(judge({ direction: -1, flips: [{}], landingTouches: [9] }).landing).toBe('hand drag');
    expect(judge({ direction: -1, flips: [{}], landingTouches: [0] }).landing).toBe('back slap');
    expect(judge({ direction: -1, flips: [{}], landingTouches: [0], endTilt: 80 }).landing).toBe('fall');
    expect(judge({ direction: -1, flips: [{}], landingTouches: [2] }).landing).toBe('fall');
  });

  it('gives the DDs of the CFSA values the rule was fitted to, and none where none is published', () => {
    const table: [string[], number][] = [
      [['L'], 2.05], [['F'], 2.3], [['dF'], 2.7], [['L', 'T'], 2.6], [['L', 'L'], 2.65], [['F', 'T'], 2.85],
      [['F', 'dF'], 3.55], [['F', 'T', 'F'], 3.75], [['T', 'T'], 2.55], [['L', 'L', 'T'], 3.25], [['F', 'F', 'F'], 4.05],
    ];
    for (const [letters, dd] of table) expect(aerialsDD('b', letters), `b${letters.join('')}`).toBe(dd);
    expect(aerialsDD('b', ['P', 'P'])).toBeUndefined();
    expect(aerialsDD('f', ['L'])).toBeUndefined();
    expect(aerialsDD('b', ['L', 'L', 'L', 'L'])).toBeUndefined();
  });
});
