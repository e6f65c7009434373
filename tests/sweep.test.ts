// The "sweep" static: a cross-section (X-Y) swept along a path (Y-Z) into the triangle mesh the
// core collides with, checked against the geometry it was drawn from (a half-pipe: decks, 0.2 m
// verticals, quarter-circle transitions, a flat bottom, a sloped path), then the two shipped pipes,
// then balls on a sweep in the real core.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { MODELS_DIR } from '../web/src/model/nodeReader';
import { parseScene, type StaticDef } from '../web/src/model/scene';
import { bench, sphere } from './benches';
import { newCore } from './helpers';

const DEG = Math.PI / 180;
const G = 9.81;
const RADIUS = 0.05;
type Mesh = Extract<StaticDef, { shape: 'mesh' }>;

const sceneText = (statics: unknown) => JSON.stringify({
  format: 'airtime-scene', version: 1, id: 's', name: 's', sport: 'halfpipe', character: 'c', palette: 'p',
  physics: { dt: 0.002, gravity: -9.81, contactErp: 0.2, contactCfm: 1e-5, jointErp: 0.6, maxSpeed: 60, solverIterations: 20 },
  duration: 5, placements: { start: { position: [0, 0, 0], yaw: 0 } }, defaultPlacement: 'start',
  statics, camera: { follow: 'b', offset: [3, 1, 0] },
});

/** A half-pipe section: decks `deck` wide at height H, 0.2 m verticals, transitions of radius H - 0.2, a flat bottom F wide. */
function pipeSection(H: number, F: number, deck: number) {
  const R = H - 0.2;
  return {
    start: [-(F / 2 + R + deck), H],
    segments: [
      { length: deck, slope: 0 }, { length: 0.2, slope: -90 }, { radius: R, to: 0 }, { length: F, slope: 0 },
      { radius: R, to: 90 }, { length: 0.2, slope: 90 }, { length: deck, slope: 0 },
    ],
  };
}

const sweep = (section: unknown, path: unknown, center = [0, 0, 0]) =>
  ({ name: 'pipe', shape: 'sweep', section, path, center, friction: 1, surface: 'snow' });

function parsed(statics: unknown[]): Mesh {
  const s = parseScene('s.json', sceneText(statics)).statics[0];
  if (s.shape !== 'mesh') throw new Error('a sweep becomes a mesh');
  return s;
}

const vertex = (m: Mesh, i: number) => [m.vertices[3 * i], m.vertices[3 * i + 1], m.vertices[3 * i + 2]];

/** The highest point of the mesh (from center) straight above or below (x, z): a vertical line through its triangles. */
function surfaceY(m: Mesh, x: number, z: number): number {
  let best = -Infinity;
  for (let t = 0; t < m.triangles.length; t += 3) {
    const [a, b, c] = [0, 1, 2].map((k) => vertex(m, m.triangles[t + k]));
    // Barycentric coordinates of (x, z) in the triangle's XZ projection.
    const det = (b[0] - a[0]) * (c[2] - a[2]) - (c[0] - a[0]) * (b[2] - a[2]);
    if (Math.abs(det) < 1e-12) continue; // a vertical piece
    const u = ((x - a[0]) * (c[2] - a[2]) - (c[0] - a[0]) * (z - a[2])) / det;
    const v = ((b[0] - a[0]) * (z - a[2]) - (x - a[0]) * (b[2] - a[2])) / det;
    if (u < -1e-9 || v < -1e-9 || u + v > 1 + 1e-9) continue;
    best = Math.max(best, a[1] + u * (b[1] - a[1]) + v * (c[1] - a[1]));
  }
  return best;
}

describe('a sweep static', () => {
  // A pipe 4.4 m deep (R 4.2 m) with a 6 m flat bottom and 2 m decks, along a path that is flat for
  // 4 m, then falls at 15 degrees for 30 m.
  const H = 4.4, R = 4.2, F = 6, slope = 15;
  const path = { start: [0, 0], segments: [{ length: 4, slope: 0 }, { radius: 10, to: -slope }, { length: 30, slope: -slope }] };
  const m = parsed([sweep(pipeSection(H, F, 2), path)]);
  // The path's height where it runs straight: the arc (R 10 m through 15 degrees) ends at z0, y0.
  const arc = 15 * DEG;
  const z0 = 4 + 10 * Math.sin(arc), y0 = -10 * (1 - Math.cos(arc));
  const pathY = (z: number) => y0 - (z - z0) * Math.tan(arc);
  const z = z0 + 12.3; // on the straight, between path points

  it('is the section raised by the path: flat bottom, transition on its circle, coping, slope', () => {
    // The flat bottom, anywhere across it.
    for (const x of [-2.9, -1, 0, 0.7, 2.9]) expect(surfaceY(m, x, z), `flat bottom at x = ${x}`).toBeCloseTo(pathY(z), 9);
    // Halfway round a transition (45 degrees): on the circle of radius R about (±(F/2), R), to the
    // chord's sag (at most R (1 - cos 1.5 degrees) = 1.4 mm).
    const x45 = F / 2 + R * Math.sin(45 * DEG), y45 = R * (1 - Math.cos(45 * DEG));
    for (const x of [-x45, x45]) {
      const y = surfaceY(m, x, z) - pathY(z);
      expect(y).toBeLessThanOrEqual(y45 + 1e-9);
      expect(y).toBeGreaterThan(y45 - 1.5e-3);
    }
    // Every transition vertex on the straight lies on its circle.
    let onCircle = 0;
    for (let i = 0; i < m.vertices.length / 3; i++) {
      const [x, y, vz] = vertex(m, i);
      if (vz < z0 - 1e-9 || Math.abs(x) <= F / 2 + 1e-9 || Math.abs(x) >= F / 2 + R - 1e-9) continue;
      expect(Math.hypot(Math.abs(x) - F / 2, y - pathY(vz) - R), `vertex ${i}`).toBeCloseTo(R, 9);
      onCircle++;
    }
    expect(onCircle).toBe(2 * 29 * 7); // 29 inner points per transition, 7 path points on the straight
    // The decks: wall height H above the flat bottom, level across.
    for (const x of [-(F / 2 + R + 1), F / 2 + R + 1.5]) expect(surfaceY(m, x, z) - pathY(z)).toBeCloseTo(H, 9);
    // The copings: one line per wall, at the top of the vertical, H above the flat bottom, all along the path.
    expect(m.lines).toHaveLength(2);
    m.lines!.forEach((l, k) => {
      expect(l.length % 3).toBe(0);
      for (let p = 0; p < l.length; p += 3) {
        expect(Math.abs(l[p]), `line ${k}`).toBeCloseTo(F / 2 + R, 12);
        if (l[p + 2] >= z0) expect(l[p + 1] - pathY(l[p + 2])).toBeCloseTo(H, 9);
      }
      expect(l[l.length - 1]).toBeCloseTo(z0 + 30 * Math.cos(arc), 9); // the path's end
    });
    expect(Math.sign(m.lines![0][0])).toBe(-1); // the left wall first
    // Below the coping the vertical: 0.2 m of wall at the coping's x, straight down to the transition.
    expect(surfaceY(m, F / 2 + R - 1e-6, z) - pathY(z)).toBeCloseTo(R, 4);
    // The path's slope: along the flat bottom and along the deck.
    for (const x of [0, F / 2 + R + 1]) {
      const d = (surfaceY(m, x, z + 10) - surfaceY(m, x, z)) / 10;
      expect(d).toBeCloseTo(-Math.tan(slope * DEG), 9);
    }
    // Before the arc, flat at the path's start.
    expect(surfaceY(m, 0, 2)).toBeCloseTo(0, 12);
  });

  it('puts the vertices at (x_section, y_path + y_section, z_path) from center', () => {
    const shifted = parsed([sweep(pipeSection(H, F, 2), path, [1, 2, 3])]);
    expect(shifted.center).toEqual([1, 2, 3]);
    expect(shifted.vertices).toEqual(m.vertices);
    expect(shifted.lines![0].slice(0, 3)).toEqual([expect.closeTo(1 - (F / 2 + R), 12), expect.closeTo(2 + H, 12), 3]);
  });

  it('faces its triangles up and toward the inside of the pipe', () => {
    let up = 0, walls = 0;
    for (let t = 0; t < m.triangles.length; t += 3) {
      const [a, b, c] = [0, 1, 2].map((k) => vertex(m, m.triangles[t + k]));
      const e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
      const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
      const len = Math.hypot(...n);
      expect(len, `triangle ${t / 3} is degenerate`).toBeGreaterThan(1e-9);
      const cx = (a[0] + b[0] + c[0]) / 3;
      expect(n[1] / len, `triangle ${t / 3} faces down`).toBeGreaterThanOrEqual(-1e-12);
      // Toward the centre line (x = 0) or straight up, never outward.
      expect((n[0] / len) * Math.sign(cx), `triangle ${t / 3} faces out of the pipe`).toBeLessThanOrEqual(1e-12);
      if (n[1] / len > 1e-9) up++;
      else walls++;
    }
    expect(walls).toBeGreaterThan(0); // the verticals: normals along ±x, toward the inside
    expect(up + walls).toBe(m.triangles.length / 3);
  });

  it('draws arcs in steps of at most 3 degrees and straights in pieces of at most 5 m', () => {
    // Section: 2 + 1 + 30 + 2 (the 6 m flat in two) + 30 + 1 + 1 points; path: 1 + 1 + 5 + 6 (30 m in six).
    const ns = 67, np = 13;
    expect(m.vertices.length / 3).toBe(ns * np);
    expect(m.triangles.length / 3).toBe(2 * (ns - 1) * (np - 1));
    // An arc that does not turn adds no point (a repeated one would make flat triangles).
    const still = parsed([sweep({ start: [0, 0], segments: [{ length: 1, slope: 0 }, { radius: 2, to: 0 }, { length: 1, slope: 0 }] }, [[0, 0], [1, 0]])]);
    expect(still.vertices.length / 3).toBe(3 * 2);
  });

  it('refuses a sweep too big for the core\'s build buffer, naming the field', () => {
    const long = { start: [0, 0], segments: [{ length: 5000, slope: -10 }] };
    expect(() => parsed([sweep(pipeSection(H, F, 2), long)])).toThrow(
      /s\.json: statics\[0\]\.path: 67 section points x 1001 path points make 67067 vertices and 132000 triangles: .* more than the core's build buffer of 65536/);
  });

  it('refuses a section whose x goes backwards, and accepts verticals', () => {
    const path2 = [[0, 0], [10, -1]];
    expect(() => parsed([sweep([[0, 1], [1, 0], [0.5, 0]], path2)])).toThrow(/statics\[0\]\.section\[2\]: x must never decrease across the section \(0\.5 after 1\)/);
    expect(() => parsed([sweep([[0, 1], [0, 1], [1, 0]], path2)])).toThrow(/statics\[0\]\.section\[1\]: the point repeats/);
    expect(() => parsed([sweep([[0, 1], [1, 0]], [[0, 0], [10, -1], [10, -2]])])).toThrow(/statics\[0\]\.path\[2\]: z must increase along the path/);
    // A box channel drawn as points: two verticals, two copings.
    const box = parsed([sweep([[-2, 1], [-1, 1], [-1, 0], [1, 0], [1, 1], [2, 1]], path2)]);
    expect(box.lines!.map((l) => [l[0], l[1]])).toEqual([[-1, 1], [1, 1]]);
    // A slope beyond vertical is not in the segment language.
    expect(() => parsed([sweep({ start: [0, 1], segments: [{ length: 1, slope: -95 }] }, path2)])).toThrow(/section\.segments\[0\]\.slope: -95 is outside \[-90, 90\]/);
  });
});

describe('the shipped half-pipes', () => {
  const pipe = (id: string) => {
    const file = `scenes/${id}.json`;
    const scene = parseScene(file, readFileSync(MODELS_DIR + file, 'utf8'));
    const s = scene.statics[0];
    if (s.shape !== 'mesh') throw new Error('the pipe is a sweep, made a mesh');
    return { scene, m: s };
  };

  for (const [id, wall, width, slope, length] of [['halfpipe-18ft', 5.4, 17.5, 16.5, 120], ['halfpipe-22ft', 6.7, 19.5, 18, 150]] as const) {
    it(`${id}: walls ${wall} m above the flat bottom, ${width} m crown to crown, ${slope} degrees, inside the core's limits`, () => {
      const { scene, m } = pipe(id);
      expect(scene.sport).toBe('halfpipe');
      expect(scene.statics).toHaveLength(1);
      expect(m.surface).toBe('snow');
      expect(m.friction).toBe(0.3);
      const nv = m.vertices.length / 3, nt = m.triangles.length / 3;
      expect(3 * (nv + nt)).toBeLessThanOrEqual(65536);
      const [left, right] = m.lines!;
      expect(right[0] - left[0]).toBeCloseTo(width, 9);
      // Along the whole path, each coping is `wall` above the flat bottom at x = 0 beside it.
      const bottom = new Map<number, number>();
      for (let i = 0; i < nv; i++) if (Math.abs(m.vertices[3 * i]) < 1e-9) bottom.set(m.vertices[3 * i + 2], m.vertices[3 * i + 1]);
      for (const l of [left, right]) {
        for (let p = 0; p < l.length; p += 3) expect(l[p + 1] - bottom.get(l[p + 2])!).toBeCloseTo(wall, 9);
      }
      // The pipe proper falls at its slope: the flat bottom's height over its middle 60 m.
      const mid = 3 + 5 * Math.sin(28 * DEG) + 12 * Math.cos(28 * DEG) + 20 * (Math.sin(28 * DEG) - Math.sin(slope * DEG)) + length / 2;
      const d = (surfaceY(m, 0, mid + 30) - surfaceY(m, 0, mid - 30)) / 60;
      expect(d).toBeCloseTo(-Math.tan(slope * DEG), 6);
      // The rider starts with the board's base 0.05 m above the start deck's level, at x = 0, the
      // board's middle 0.8 m onto the rollover (the 3 m deck's end) so it drops in at once, facing so
      // its left points down the pipe.
      const start = scene.placements[scene.defaultPlacement];
      expect(start.position[1] - surfaceY(m, 0, 1)).toBeCloseTo(0.05, 9);
      expect(start.position[2]).toBeCloseTo(3.8, 9);
      expect(surfaceY(m, 0, start.position[2])).toBeLessThan(surfaceY(m, 0, 1));
      expect(start.yaw).toBeCloseTo(-Math.PI / 2, 12);
      // yaw about +Y turns the character's +X to (cos yaw, 0, -sin yaw): down the pipe.
      expect([Math.cos(start.yaw), -Math.sin(start.yaw)]).toEqual([expect.closeTo(0, 12), expect.closeTo(1, 12)]);
    });
  }
});

describe('a sweep in the core', () => {
  // A small pipe: 2 m walls (R 1.8 m), a 2 m flat bottom, 1 m decks, 10 m long and level.
  const statics = [sweep(pipeSection(2, 2, 1), { start: [-5, 0], segments: [{ length: 10, slope: 0 }] })];
  const ball = (x: number, y: number, z: number) =>
    bench({ gravity: -G, bodies: [{ ...sphere('ball', 1, 0.4 * RADIUS * RADIUS, [x, y, z], true), shape: { type: 'sphere', radius: RADIUS } }], joints: [], statics });
  const read = (core: Awaited<ReturnType<typeof newCore>>) => {
    const out = new Float64Array(13);
    core.readState(out);
    return Array.from(out);
  };

  it('holds a ball dropped on the flat bottom at the mesh\'s height', async () => {
    const b = ball(0.3, 0.5, 1.2);
    const m = b.scene.statics[0] as Mesh;
    const core = await newCore(b);
    core.step(Math.round(1.5 / core.dt));
    const s = read(core);
    expect(s[1] - RADIUS).toBeCloseTo(surfaceY(m, s[0], s[2]), 2);
    expect(s[1] - RADIUS).toBeCloseTo(0, 2);
    expect(Math.hypot(s[7], s[8], s[9])).toBeLessThan(0.01);
  });

  it('rolls a ball released on a transition down into the flat bottom, at the speed its drop gives', async () => {
    // Halfway round the left transition (45 degrees), just clear of it.
    const R = 1.8;
    const x = -(1 + R * Math.sin(45 * DEG)), surface = R * (1 - Math.cos(45 * DEG));
    const y = surface + RADIUS * Math.SQRT2 + 0.002;
    const core = await newCore(ball(x, y, 0));
    let s = read(core);
    let crossed: number[] | undefined;
    while (core.time < 3 && !crossed) {
      core.step(1);
      s = read(core);
      if (s[0] > 0) crossed = s;
    }
    expect(crossed, 'the ball reaches the pipe\'s centre line').toBeDefined();
    // On the flat bottom, rolling along +x; a solid ball rolling without slipping: v^2 = 2 g h / 1.4.
    expect(crossed![1] - RADIUS).toBeCloseTo(0, 2);
    const drop = y - RADIUS;
    // Within a few per cent below (the first touch and the 3 degree facets take a little), never above.
    const ratio = crossed![7] / Math.sqrt((2 * G * drop) / 1.4);
    expect(ratio).toBeGreaterThan(0.97);
    expect(ratio).toBeLessThan(1.002);
    expect(Math.abs(crossed![9])).toBeLessThan(0.01); // straight across, not along the pipe
  });

  for (const id of ['halfpipe-18ft', 'halfpipe-22ft']) {
    it(`builds the shipped ${id}, holding a ball on its start deck and rolling one down its flat bottom`, async () => {
      const file = `scenes/${id}.json`;
      const text = readFileSync(MODELS_DIR + file, 'utf8');
      const m = parseScene(file, text).statics[0] as Mesh;
      const at = async (z: number) => {
        const y = surfaceY(m, 0, z) + RADIUS + 0.01;
        const core = await newCore(bench({
          gravity: -G, bodies: [{ ...sphere('ball', 1, 0.4 * RADIUS * RADIUS, [0, y, z], true), shape: { type: 'sphere', radius: RADIUS } }],
          joints: [], statics: JSON.parse(text).statics,
        }));
        core.step(250);
        return read(core);
      };
      const deck = await at(1.5);
      expect(deck[1] - RADIUS).toBeCloseTo(surfaceY(m, deck[0], deck[2]), 2);
      expect(Math.hypot(deck[7], deck[8], deck[9])).toBeLessThan(0.01);
      // 60 m down, on the pipe's slope, the ball rolls downhill (+z) along the flat bottom's centre
      // line: 5/7 g sin(slope), about 2 m/s², for most of the 0.5 s.
      const pipe = await at(60);
      expect(pipe[1] - RADIUS).toBeCloseTo(surfaceY(m, pipe[0], pipe[2]), 2);
      expect(pipe[9]).toBeGreaterThan(0.7);
      expect(Math.abs(pipe[0])).toBeLessThan(0.01);
    });
  }
});
