// The dive judge on hand-made trajectories: rotations and poses built here, so its counting and
// position rules are checked independently of the simulator.
import { describe, expect, it } from 'vitest';
import { degreeOfDifficulty5m, type Group, type Position } from '../web/src/sports/diving/difficulty';
import { diveCode, judgeDive, type JudgeBodies, type JudgeSample } from '../web/src/sports/diving/diveJudge';
import { diving } from '../web/src/sports/diving';

type Q = [number, number, number, number]; // x y z w
const axisAngle = (axis: [number, number, number], a: number): Q => [axis[0] * Math.sin(a / 2), axis[1] * Math.sin(a / 2), axis[2] * Math.sin(a / 2), Math.cos(a / 2)];
function mul(a: Q, b: Q): Q {
  const [ax, ay, az, aw] = a, [bx, by, bz, bw] = b;
  return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz];
}
function rot(q: Q, v: [number, number, number]): [number, number, number] {
  const p = mul(mul(q, [v[0], v[1], v[2], 0]), [-q[0], -q[1], -q[2], q[3]]);
  return [p[0], p[1], p[2]];
}
const DEG = Math.PI / 180;
const BODIES: JudgeBodies = { pelvis: 0, torso: 1, head: 2, thighs: [7, 8], shanks: [9, 10], feet: [11, 12] };

interface Script {
  facing: 'water' | 'platform';
  somersaultDeg: number; // + forward (the way the diver faces)
  twistDeg?: number;
  /** Hip and knee bends (deg) held over [from, to] seconds of a 1.2 s flight. */
  hold?: { hip: number; knee: number; from: number; to: number };
}

/** A dive sampled every 10 ms: 0.2 s on the platform, 1.2 s of flight, then the water. */
function dive(s: Script): JudgeSample[] {
  const samples: JudgeSample[] = [];
  const yaw = axisAngle([0, 1, 0], s.facing === 'water' ? 0 : Math.PI);
  for (let k = 0; k <= 150; k++) {
    const t = k * 0.01;
    const f = Math.min(1, Math.max(0, (t - 0.2) / 1.2));
    const body = mul(mul(yaw, axisAngle([1, 0, 0], f * s.somersaultDeg * DEG)), axisAngle([0, 1, 0], f * (s.twistDeg ?? 0) * DEG));
    const h = s.hold && t - 0.2 >= s.hold.from && t - 0.2 <= s.hold.to ? s.hold : { hip: 0, knee: 0 };
    const thigh = mul(body, axisAngle([-1, 0, 0], h.hip * DEG));
    const shank = mul(thigh, axisAngle([1, 0, 0], h.knee * DEG));
    const com: [number, number, number] = [0, 6 - 4 * f * f, 2 * f];
    const poses: [Q, [number, number, number]][] = [];
    const put = (q: Q, offset: [number, number, number]) => {
      const o = rot(body, offset);
      poses.push([q, [com[0] + o[0], com[1] + o[1], com[2] + o[2]]]);
    };
    put(body, [0, 0, 0]); // pelvis
    put(body, [0, 0.3, 0]); // torso
    put(body, [0, 0.65, 0]); // head
    for (let i = 0; i < 4; i++) put(body, [0, 0.3, 0]); // arms
    put(thigh, [0.08, -0.2, 0]);
    put(thigh, [-0.08, -0.2, 0]);
    put(shank, [0.08, -0.6, 0]);
    put(shank, [-0.08, -0.6, 0]);
    put(body, [0.08, -0.9, 0]);
    put(body, [-0.08, -0.9, 0]);
    const flat: number[] = [];
    for (const [q, p] of poses) flat.push(...p, ...q);
    samples.push({ t, onPlatform: t < 0.2, inWater: t >= 1.4, bodies: flat });
  }
  return samples;
}

const judge = (s: Script) => judgeDive({ samples: dive(s), stride: 7, bodies: BODIES, outward: [0, 0, 1] })!;

describe('the dive judge', () => {
  it('names a forward dive straight, head first and vertical', () => {
    const v = judge({ facing: 'water', somersaultDeg: 180 });
    expect(v.code).toBe('101A');
    expect(v.name).toBe('forward dive straight');
    expect(v.dd).toBe(1.4);
    expect(v.halfSomersaults).toBe(1);
    expect(v.entry!.headFirst).toBe(true);
    expect(v.entry!.angleDeg).toBeLessThan(0.5);
  });

  it('calls an entry more than 60 degrees from vertical flat, not head first, and not a good entry', () => {
    // A forward rotation of 100 degrees: the body meets the water 80 degrees from vertical, head low.
    const v = judge({ facing: 'water', somersaultDeg: 100 });
    expect(v.entry!.headFirst).toBe(true);
    expect(v.entry!.angleDeg).toBeCloseTo(80, 0);
    expect(v.summary).toContain('entry flat 80° from vertical');
    expect(diving.view(v)).toMatchObject({ good: false, details: expect.arrayContaining(['entry flat 80° from vertical']) });
    // 45 degrees is still head first, and good.
    const steep = judge({ facing: 'water', somersaultDeg: 135 });
    expect(steep.summary).toContain('entry head first 45° from vertical');
    expect(diving.view(steep).good).toBe(true);
  });

  it('tells the four groups apart by facing and rotation', () => {
    expect(judge({ facing: 'water', somersaultDeg: 540, hold: { hip: 120, knee: 10, from: 0.2, to: 0.9 } }).code).toBe('103B');
    expect(judge({ facing: 'platform', somersaultDeg: -900, hold: { hip: 130, knee: 130, from: 0.1, to: 1.0 } }).code).toBe('205C');
    expect(judge({ facing: 'water', somersaultDeg: -540, hold: { hip: 120, knee: 5, from: 0.2, to: 0.9 } }).code).toBe('303B');
    const inward = judge({ facing: 'platform', somersaultDeg: 540, hold: { hip: 130, knee: 130, from: 0.2, to: 0.9 } });
    expect(inward.code).toBe('403C');
    expect(inward.name).toBe('inward 1½ somersaults tuck');
    expect(inward.dd).toBe(2.2);
  });

  it('counts half somersaults by rounding the rotation', () => {
    expect(judge({ facing: 'water', somersaultDeg: 180 + 70 }).halfSomersaults).toBe(1);
    expect(judge({ facing: 'water', somersaultDeg: 180 + 100 }).halfSomersaults).toBe(2);
    expect(judge({ facing: 'water', somersaultDeg: 1260, hold: { hip: 140, knee: 140, from: 0.1, to: 1.1 } }).code).toBe('107C');
  });

  it('counts twists and calls an untucked twisting dive free', () => {
    const v = judge({ facing: 'water', somersaultDeg: 540, twistDeg: 360 });
    expect(v.code).toBe('5132D');
    expect(v.group).toBe('twisting');
    expect(v.name).toBe('forward 1½ somersaults 1 twist free');
    expect(v.dd).toBe(2.2);
    expect(Math.abs(v.twistDeg)).toBeCloseTo(360, 0);
    expect(judge({ facing: 'water', somersaultDeg: 540, twistDeg: 80 }).halfTwists).toBe(0);
  });

  it('needs a tuck or pike held for 0.15 s: a brief pike in a straight dive is still straight', () => {
    expect(judge({ facing: 'water', somersaultDeg: 180, hold: { hip: 120, knee: 0, from: 0.3, to: 0.4 } }).position).toBe('A');
    expect(judge({ facing: 'water', somersaultDeg: 180, hold: { hip: 120, knee: 0, from: 0.3, to: 0.5 } }).position).toBe('B');
    expect(judge({ facing: 'water', somersaultDeg: 180, hold: { hip: 120, knee: 120, from: 0.3, to: 0.5 } }).position).toBe('C');
  });

  it('calls a dive straight only when the straight body is held through the flight', () => {
    const straight = judge({ facing: 'water', somersaultDeg: 180 });
    expect(straight.position).toBe('A');
    expect(straight.held.straightShare).toBeGreaterThan(0.99);
    expect(straight.held.straight).toBeCloseTo(1.2, 1);
    // A fall from a crouch: hips bent 86 degrees and knees 72 for the first 0.7 s of 1.2 s.
    const crouched = judge({ facing: 'water', somersaultDeg: 180, hold: { hip: 86, knee: 72, from: 0, to: 0.7 } });
    expect(crouched.held).toMatchObject({ tuck: 0, pike: 0 });
    expect(crouched.held.straightShare).toBeGreaterThan(0.35);
    expect(crouched.held.straightShare).toBeLessThan(0.5);
    expect(crouched.position).toBeNull();
    expect(crouched.code).toBe('101');
    expect(crouched.name).toBe('forward dive, position not held');
    expect(crouched.dd).toBeUndefined();
    expect(crouched.summary).toMatch(/^101, forward dive, position not held, no DD, entry head first/);
    // Knees bent with the hips open is neither a tuck nor a pike, nor straight.
    expect(judge({ facing: 'water', somersaultDeg: 180, hold: { hip: 40, knee: 120, from: 0.2, to: 0.9 } }).position).toBeNull();
    // A slight bend (under 20 degrees) is still straight; the straight share is the evidence.
    expect(judge({ facing: 'water', somersaultDeg: 180, hold: { hip: 15, knee: 15, from: 0, to: 1.2 } }).position).toBe('A');
    expect(judge({ facing: 'water', somersaultDeg: 180, hold: { hip: 25, knee: 0, from: 0, to: 1.2 } }).position).toBeNull();
  });

  it('sees a feet-first entry', () => {
    const v = judge({ facing: 'water', somersaultDeg: 360 });
    expect(v.code).toBe('102A');
    expect(v.entry!.headFirst).toBe(false);
    expect(v.name).toBe('forward 1 somersault straight');
  });

  it('gives no verdict for a dive that never left the platform', () => {
    const still = dive({ facing: 'water', somersaultDeg: 0 }).map((s) => ({ ...s, onPlatform: true, inWater: false }));
    expect(judgeDive({ samples: still, stride: 7, bodies: BODIES, outward: [0, 0, 1] })).toBeNull();
  });
});

describe('degree of difficulty on the 5 m platform', () => {
  it('matches the pre-2009 table for every dive of the paper', () => {
    const table: Record<string, number> = {
      '101A': 1.4, '101B': 1.3, '101C': 1.2, '103B': 1.7, '103C': 1.6, '105B': 2.6, '107C': 3.0,
      '201A': 1.6, '201B': 1.5, '201C': 1.4, '203B': 2.1, '203C': 1.8, '205C': 2.7,
      '301A': 1.7, '301B': 1.6, '301C': 1.5, '303B': 2.2, '303C': 1.9, '305C': 2.7,
      '401A': 1.8, '401B': 1.5, '401C': 1.4, '403B': 2.4, '403C': 2.2, '405B': 3.4, '405C': 3.1, '407C': 3.8,
      '5132D': 2.2,
    };
    const groups: Group[] = ['forward', 'back', 'reverse', 'inward'];
    for (const [code, dd] of Object.entries(table)) {
      const twisting = code.length === 5;
      const group = groups[Number(code[twisting ? 1 : 0]) - 1];
      const half = Number(code[2]);
      const twists = twisting ? Number(code[3]) : 0;
      const position = code.at(-1) as Position;
      expect(diveCode(group, half, twists, position)).toBe(code);
      expect(degreeOfDifficulty5m(group, half, twists, position), code).toBe(dd);
    }
  });
});

describe('degree of difficulty beyond the paper\'s dives', () => {
  // Each value summed by hand from the pre-2009 component tables (domain-data.md 2.2):
  // A somersaults + B position + C twists + D approach, E taken as 0.
  const table: [string, number | undefined, string][] = [
    ['102A', 1.5, 'A 1.2 + B 0.3'],
    ['104C', 2.0, 'A 2.0 + B 0'],
    ['105C', 2.4, 'A 2.4 + B 0'],
    ['106C', 2.7, 'A 2.7 + B 0'],
    ['202C', 1.5, 'A 1.2 + B 0.1 + D 0.2'],
    ['204B', 2.5, 'A 2.0 + B 0.3 + D 0.2'],
    ['302B', 1.7, 'A 1.2 + B 0.2 + D 0.3'],
    ['402C', 1.5, 'A 1.2 - B 0.3 + D 0.6'],
    ['404C', 2.6, 'A 2.0 + B 0.1 + D 0.5'],
    ['407B', 4.1, 'A 3.0 + B 0.6 + D 0.5'],
    ['5122D', 1.9, 'A 1.2 + B 0.1 + C 0.6'],
    ['5134D', 2.6, 'A 1.6 + B 0 + C 1.0'],
    ['5136D', 3.0, 'A 1.6 + B 0 + C 1.4'],
    ['5221D', 1.7, 'A 1.2 + B 0.1 + C 0.2 + D 0.2'],
    ['5231D', 2.1, 'A 1.6 - B 0.1 + C 0.4 + D 0.2'],
    ['5233D', 2.5, 'A 1.6 - B 0.1 + C 0.8 + D 0.2'],
    ['5331D', 2.2, 'A 1.6 - B 0.1 + C 0.4 + D 0.3'],
    // Combinations the table has no value for.
    ['107A', undefined, 'no straight position at 3-3½ somersaults'],
    ['405A', undefined, 'no inward straight at 2½ somersaults'],
    ['5471D', undefined, 'no inward free at 3-3½ somersaults'],
    ['109C', undefined, 'no 4½ somersaults at 5 m'],
  ];
  for (const [code, dd, why] of table) {
    it(`${code}: ${dd ?? 'none'} (${why})`, async () => {
      const { parseDiveCode } = await import('../web/src/sports/diving/difficulty');
      const p = parseDiveCode(code)!;
      expect(degreeOfDifficulty5m(p.group, p.halfSomersaults, p.halfTwists, p.position)).toBe(dd);
    });
  }
});

describe('dive codes', () => {
  it('split into group, somersaults, twists and position', async () => {
    const { parseDiveCode } = await import('../web/src/sports/diving/difficulty');
    expect(parseDiveCode('105B')).toEqual({ group: 'forward', halfSomersaults: 5, halfTwists: 0, position: 'B' });
    expect(parseDiveCode('5132D')).toEqual({ group: 'forward', halfSomersaults: 3, halfTwists: 2, position: 'D' });
    expect(parseDiveCode('407c')?.group).toBe('inward');
    expect(parseDiveCode('105X')).toBeUndefined();
    expect(parseDiveCode('<b>')).toBeUndefined();
  });
});
