// The three terrains of the paper's gamepad snowboarder (section 4.3): a shallow slope with flags,
// one with small jump ramps, one leading to a drop-off into a steeper slope, each bounded left and
// right by quarter-pipes (scenes ride-flags, ride-ramps, ride-dropoff, written by
// scripts/rideTerrains.ts). Checked from the shipped files through the loader: they build in the
// core, the runs are long enough for a minute's ride, the walls bound them, the features have the
// sizes they were drawn with, and a crouched rider glides down the first part of each.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { buildScenes } from '../scripts/rideTerrains';
import { loadSceneBundle, type ModelIndex, type SceneBundle } from '../web/src/model/bundle';
import { MODELS_DIR, nodeReader } from '../web/src/model/nodeReader';
import { resolveAction } from '../web/src/model/palette';
import { parseScene, type SceneDef, type StaticDef } from '../web/src/model/scene';
import { newCore } from './helpers';

const DEG = Math.PI / 180;
const G = 9.81;
const IDS = ['ride-flags', 'ride-ramps', 'ride-dropoff'] as const;
type Id = (typeof IDS)[number];
type Mesh = Extract<StaticDef, { shape: 'mesh' }>;

// The scenes are read with an index of their own, so these tests do not depend on index.json.
const INDEX: ModelIndex = { scenes: IDS.map((id) => ({ id, file: `scenes/${id}.json`, name: id, sport: 'ride' })), motions: [] };
const bundles = new Map<Id, Promise<SceneBundle>>();
const bundle = (id: Id) => {
  if (!bundles.has(id)) bundles.set(id, loadSceneBundle(nodeReader, id, INDEX));
  return bundles.get(id)!;
};
const fileText = (id: string) => readFileSync(`${MODELS_DIR}scenes/${id}.json`, 'utf8');
const scene = (id: string): SceneDef => parseScene(`scenes/${id}.json`, fileText(id));
const meshes = (s: SceneDef): Mesh[] => s.statics.map((m) => {
  if (m.shape !== 'mesh') throw new Error(`${m.name} is not a sweep`);
  return m;
});

const vertex = (m: Mesh, i: number): [number, number, number] => [m.vertices[3 * i], m.vertices[3 * i + 1], m.vertices[3 * i + 2]];
/** Points across the section: the vertices of the first path point (all with its z). */
const sectionPoints = (m: Mesh) => {
  let n = 0;
  while (m.vertices[3 * n + 2] === m.vertices[2]) n++;
  return n;
};
/** The index across the section of the point on the centre line (x = 0). */
const centreColumn = (m: Mesh) => {
  const ns = sectionPoints(m);
  for (let i = 0; i < ns; i++) if (Math.abs(m.vertices[3 * i]) < 1e-6) return i;
  throw new Error('no section point at x = 0');
};

/** The riding surface's centre line [z, y] over every sweep of a scene, seams counted once. */
function centreLine(s: SceneDef): [number, number][] {
  const out: [number, number][] = [];
  for (const m of meshes(s)) {
    const ns = sectionPoints(m), c = centreColumn(m);
    for (let j = 0; j * ns < m.vertices.length / 3; j++) {
      const [, y, z] = vertex(m, j * ns + c);
      if (out.length > 0 && z === out[out.length - 1][0]) continue;
      out.push([z, y]);
    }
  }
  return out;
}

const lengthOf = (line: [number, number][]) => line.slice(1).reduce((s, p, i) => s + Math.hypot(p[0] - line[i][0], p[1] - line[i][1]), 0);
/** Each piece of a line: where it starts, its length and its slope (degrees, + uphill as z grows). */
const piecesOf = (line: [number, number][]) => line.slice(1).map((p, i) => {
  const [z0, y0] = line[i];
  return { z0, y0, z1: p[0], y1: p[1], length: Math.hypot(p[0] - z0, p[1] - y0), slope: Math.atan2(p[1] - y0, p[0] - z0) / DEG };
});
const heightOn = (line: [number, number][], z: number) => {
  for (let i = 1; i < line.length; i++) if (z <= line[i][0]) return line[i - 1][1] + ((line[i][1] - line[i - 1][1]) * (z - line[i - 1][0])) / (line[i][0] - line[i - 1][0]);
  throw new Error(`z = ${z} is past the run`);
};

/** The highest point of the scene's sweeps straight above or below (x, z). */
function surfaceY(s: SceneDef, x: number, z: number): number {
  let best = -Infinity;
  for (const m of meshes(s)) {
    for (let t = 0; t < m.triangles.length; t += 3) {
      const [a, b, c] = [0, 1, 2].map((k) => vertex(m, m.triangles[t + k]));
      if (Math.max(a[2], b[2], c[2]) < z - 1e-9 || Math.min(a[2], b[2], c[2]) > z + 1e-9) continue;
      const det = (b[0] - a[0]) * (c[2] - a[2]) - (c[0] - a[0]) * (b[2] - a[2]);
      if (Math.abs(det) < 1e-12) continue; // a vertical piece
      const u = ((x - a[0]) * (c[2] - a[2]) - (c[0] - a[0]) * (z - a[2])) / det;
      const v = ((b[0] - a[0]) * (z - a[2]) - (x - a[0]) * (b[2] - a[2])) / det;
      if (u < -1e-9 || v < -1e-9 || u + v > 1 + 1e-9) continue;
      best = Math.max(best, m.center[1] + a[1] + u * (b[1] - a[1]) + v * (c[1] - a[1]));
    }
  }
  return best;
}

/**
 * How long a rider takes down a line, by a point mass that stays on it: gravity along the slope,
 * the board's friction along the base (the scene's mu), and air drag at a C_dA of 0.4 m² (the
 * research notes' 0.20-0.47, 4.4) — less drag than the simulated crouched rider shows (it settles
 * at 13-14 m/s on 7 degrees, about 0.5 m²), so the point mass is the faster and its times the
 * shorter. From rest at `fromZ` until it stops or reaches the end; `at` traces [t, z] on the way.
 */
function pointMass(line: [number, number][], fromZ: number, mu: number, mass: number) {
  const k = (1.2 * 0.4) / (2 * mass); // drag per unit mass: k v^2
  let t = 0, v2 = 0, z = fromZ;
  const trace: [number, number][] = [[0, fromZ]];
  for (const p of piecesOf(line)) {
    if (p.z1 <= fromZ) continue;
    const phi = p.slope * DEG;
    const a = -G * (Math.sin(phi) + mu * Math.cos(phi));
    const length = p.z0 < fromZ ? (p.length * (p.z1 - fromZ)) / (p.z1 - p.z0) : p.length;
    const steps = Math.max(1, Math.ceil(length / 0.25));
    const ds = length / steps;
    for (let i = 0; i < steps; i++) {
      const next = v2 + 2 * ds * (a - k * v2);
      if (next <= 0) return { time: t, stopped: true, at: trace }; // it stops within this step
      t += (2 * ds) / (Math.sqrt(v2) + Math.sqrt(next)); // at the mean speed
      v2 = next;
      z += ds * Math.cos(phi);
      trace.push([t, z]);
    }
  }
  return { time: t, stopped: false, at: trace };
}
const zAtTime = (trace: [number, number][], t: number) => trace.find(([tt]) => tt >= t)?.[1] ?? trace[trace.length - 1][1];

describe('the ride terrains', () => {
  it('are what scripts/rideTerrains.ts writes (run npx tsx scripts/rideTerrains.ts after changing it)', () => {
    const built = buildScenes();
    expect(Object.keys(built).sort()).toEqual(IDS.map((id) => `public/models/scenes/${id}.json`).sort());
    for (const id of IDS) expect(fileText(id), id).toBe(built[`public/models/scenes/${id}.json`]);
  });

  for (const id of IDS) {
    it(`${id}: loads with its character and palette and builds in the core, as the half-pipe's physics`, async () => {
      const b = await bundle(id);
      const s = b.scene;
      expect(s.sport).toBe('ride');
      expect(s.character).toBe('characters/snowboarder.json');
      expect(s.palette).toBe('palettes/ride.json');
      expect(s.duration).toBe(120);
      expect(JSON.parse(fileText(id)).description.length).toBeGreaterThan(400);
      const pipe = parseScene('scenes/halfpipe-18ft.json', readFileSync(`${MODELS_DIR}scenes/halfpipe-18ft.json`, 'utf8'));
      expect(s.physics).toEqual(pipe.physics);
      expect(s.contactMaterials).toEqual(pipe.contactMaterials);
      expect(s.touchdown).toEqual(pipe.touchdown);
      expect(s.air).toEqual({ density: 1.2, wind: [0, 0, 0] });
      expect(s.stabilizer).toEqual({ kind: 'lean', body: 'pelvis', ankles: ['foot_l', 'foot_r'], board: 'board', axis: [1, 0, 0], kp: 1500, kd: 150, maxForce: 250, vertical: 'apparent', target: 'balance', on: true });
      expect(s.camera).toEqual({ follow: 'pelvis', offset: [0, 3, -8], fov: 55, lag: 0.15, chase: 0.8 });
      expect(b.palette.action('crouch')).toBeDefined();
      const core = await newCore(b);
      expect(core.bodyCount).toBe(b.character.bodies.length);
      core.step(10);
      expect(core.blownUp).toBe(false);
    });

    it(`${id}: sweeps within the build buffer that meet end to end with no step at a seam`, () => {
      const ms = meshes(scene(id));
      expect(ms.length).toBeGreaterThanOrEqual(2);
      expect(ms.length).toBeLessThanOrEqual(32);
      const ns = sectionPoints(ms[0]);
      for (const m of ms) {
        expect(3 * (m.vertices.length / 3 + m.triangles.length / 3)).toBeLessThanOrEqual(65536);
        expect(m.surface).toBe('snow');
        expect(m.center).toEqual([0, 0, 0]);
        expect(sectionPoints(m)).toBe(ns);
      }
      for (let k = 0; k + 1 < ms.length; k++) {
        const end = ms[k].vertices.slice(ms[k].vertices.length - 3 * ns);
        expect(ms[k + 1].vertices.slice(0, 3 * ns), `seam ${k + 1}`).toEqual(end); // to the bit
      }
    });

    it(`${id}: a run of more than 60 s, 700 m and more`, async () => {
      const s = (await bundle(id)).scene;
      const line = centreLine(s);
      expect(lengthOf(line)).toBeGreaterThan(700);
      const mass = (await bundle(id)).character.bodies.reduce((sum, b) => sum + b.mass, 0);
      const est = pointMass(line, s.placements.start.position[2], s.contactMaterials[0].along, mass);
      expect(est.time, `${est.time.toFixed(1)} s`).toBeGreaterThan(60);
      // It comes to rest on the stop bank at the end, short of the end.
      expect(est.stopped).toBe(true);
      expect(zAtTime(est.at, Infinity)).toBeGreaterThan(line[line.length - 1][0] - 40);
    });

    it(`${id}: bounded on both sides by quarter-pipes: a 30 m flat between walls 3.5 m high that rise to vertical`, () => {
      const s = scene(id);
      for (const m of meshes(s)) {
        const ns = sectionPoints(m), c = centreColumn(m);
        const rows = m.vertices.length / 3 / ns;
        // The section (first path point), heights above the centre line.
        const sec = Array.from({ length: ns }, (_, i) => { const v = vertex(m, i); return [v[0], v[1] - m.vertices[3 * c + 1]]; });
        const flat = sec.filter(([, y]) => Math.abs(y) < 1e-9).map(([x]) => x);
        expect(Math.min(...flat)).toBeCloseTo(-15, 6);
        expect(Math.max(...flat)).toBeCloseTo(15, 6);
        for (const side of [-1, 1]) {
          // Outward from the flat, the wall never falls until its coping, then the deck is level.
          const out = sec.filter(([x]) => side * x >= 15 - 1e-9).sort((p, q) => side * (p[0] - q[0]) || p[1] - q[1]);
          const top = Math.max(...out.map(([, y]) => y));
          expect(top).toBeCloseTo(3.5, 9);
          const coping = out.findIndex(([, y]) => y === top);
          for (let i = 1; i <= coping; i++) expect(out[i][1]).toBeGreaterThanOrEqual(out[i - 1][1] - 1e-12);
          // Below the coping a vertical, and the transition meets it near vertical (within 3 degrees).
          expect(out[coping - 1][0]).toBe(out[coping][0]);
          const [a, b] = [out[coping - 2], out[coping - 1]];
          expect(Math.atan2(b[1] - a[1], side * (b[0] - a[0])) / DEG).toBeGreaterThan(87);
          expect(out.slice(coping).every(([, y]) => y === top)).toBe(true);
          expect(side * out[out.length - 1][0] - side * out[coping][0]).toBeCloseTo(3, 6); // the deck
        }
        // All along the path the copings stand 3.5 m above the centre line beside them.
        expect(m.lines).toHaveLength(2);
        for (const l of m.lines!) {
          expect(l.length / 3).toBe(rows);
          for (let j = 0; j < rows; j++) expect(l[3 * j + 1] - m.vertices[3 * (j * ns + c) + 1]).toBeCloseTo(3.5, 9);
        }
        expect(m.lines![0][0]).toBeCloseTo(-(15 + 3.3), 9);
        expect(m.lines![1][0]).toBeCloseTo(15 + 3.3, 9);
      }
    });

    it(`${id}: the rider starts at rest on the flat start deck, nose down the run, over the rollover`, () => {
      const s = scene(id);
      const p = s.placements[s.defaultPlacement];
      expect(s.defaultPlacement).toBe('start');
      expect(p.position[0]).toBe(0);
      expect(p.position[1] - surfaceY(s, 0, 1)).toBeCloseTo(0.05, 9);
      expect(surfaceY(s, 0, 0.5)).toBe(surfaceY(s, 0, 2.9)); // the deck is flat
      expect(surfaceY(s, 0, p.position[2])).toBeLessThan(surfaceY(s, 0, 1)); // the board's middle over the rollover
      expect(surfaceY(s, 0, p.position[2] - 0.775)).toBeGreaterThan(surfaceY(s, 0, 1) - 1e-3); // its tail at the deck's end
      // yaw about +Y turns the character's left (a regular rider's nose, +X) to (cos yaw, 0, -sin yaw): +z.
      expect([Math.cos(p.yaw), -Math.sin(p.yaw)]).toEqual([expect.closeTo(0, 12), expect.closeTo(1, 12)]);
      expect(p.run).toEqual([0, 0, 1]);
    });
  }
});

describe('the flags', () => {
  const s = scene('ride-flags');
  const gates = s.course!.gates;

  it('are 12-20 gates in order down the run, each at least 2 m wide, poles on the riding surface', () => {
    expect(gates.length).toBeGreaterThanOrEqual(12);
    expect(gates.length).toBeLessThanOrEqual(20);
    const line = centreLine(s);
    gates.forEach((g, i) => {
      // Going down +z the rider's left is +x.
      expect(g.left[2]).toBe(g.right[2]);
      expect(g.left[0] - g.right[0], `gate ${i + 1}`).toBeGreaterThanOrEqual(2);
      if (i > 0) expect(g.left[2] - gates[i - 1].left[2]).toBeGreaterThanOrEqual(20);
      for (const foot of [g.left, g.right]) {
        expect(Math.abs(foot[0])).toBeLessThan(15 - 2); // on the flat, clear of the transitions
        expect(foot[1], `gate ${i + 1}`).toBeCloseTo(surfaceY(s, foot[0], foot[2]), 6);
      }
      // Past the drop-in and before the run-out: on the slope.
      expect(g.left[2]).toBeGreaterThan(50);
      expect(heightOn(line, g.left[2] + 20)).toBeLessThan(heightOn(line, g.left[2]) - 2);
      // Alternately to the rider's left and right of the centre line.
      expect(Math.sign(g.left[0] + g.right[0])).toBe(i % 2 === 0 ? 1 : -1);
    });
    // Spread over the run: the last more than 500 m below the first.
    expect(gates[gates.length - 1].left[2] - gates[0].left[2]).toBeGreaterThan(500);
  });

  it('are drawn as thin red and blue poles 1.6 m tall standing on the gates\' feet', () => {
    expect(s.scenery).toHaveLength(2 * gates.length);
    expect(s.scenery.length).toBeLessThanOrEqual(64);
    gates.forEach((g, i) => {
      for (const foot of [g.left, g.right]) {
        const pole = s.scenery.find((p) => Math.abs(p.center[0] - foot[0]) < 1e-9 && Math.abs(p.center[2] - foot[2]) < 1e-9);
        expect(pole, `gate ${i + 1}`).toBeDefined();
        expect(pole!.size).toEqual([0.05, 1.6, 0.05]);
        expect(pole!.center[1] - pole!.size[1] / 2).toBeCloseTo(foot[1], 9);
        expect(pole!.color).toBe(i % 2 === 0 ? '#d62828' : '#1d4ed8');
      }
    });
  });
});

/** Runs of consecutive pieces that climb (z growing, y too), before the run-out's stop bank. */
function climbs(line: [number, number][]) {
  const pieces = piecesOf(line);
  const out: { first: number; last: number }[] = [];
  pieces.forEach((p, i) => {
    if (p.slope <= 0.5) return;
    if (out.length > 0 && out[out.length - 1].last === i - 1) out[out.length - 1].last = i;
    else out.push({ first: i, last: i });
  });
  return { pieces, kickers: out.filter((r) => r.last < pieces.length - 1 - 2) };
}

describe('the ramps', () => {
  const s = scene('ride-ramps');
  const line = centreLine(s);
  const { pieces, kickers } = climbs(line);

  it('are small kickers across the run, 1-1.5 m high with 20-25 degree lips, each followed by a 25-30 degree landing', () => {
    expect(kickers.length).toBeGreaterThanOrEqual(4);
    let lastEnd = -Infinity;
    for (const k of kickers) {
      // The approach: the last whole piece of straight before the kicker's transition.
      const before = pieces.slice(0, k.first).reverse().find((p) => p.length > 4)!;
      const lip = pieces[k.last];
      expect(before.slope).toBeLessThan(0);
      expect(before.slope).toBeGreaterThan(-8);
      expect(lip.slope).toBeGreaterThanOrEqual(20 - 1e-6);
      expect(lip.slope).toBeLessThanOrEqual(25);
      // The lip's height above the approach slope's line carried on under it.
      const lineY = before.y1 + Math.tan(before.slope * DEG) * (lip.z1 - before.z1);
      expect(lip.y1 - lineY).toBeGreaterThanOrEqual(1);
      expect(lip.y1 - lineY).toBeLessThanOrEqual(1.5);
      // Within 30 m of the lip a landing: at least 10 m of 25-30 degrees down.
      const landing = pieces.filter((p) => p.z0 >= lip.z1 && p.z1 <= lip.z1 + 30 && p.slope <= -25 + 1e-6 && p.slope >= -30);
      expect(landing.reduce((sum, p) => sum + p.length, 0)).toBeGreaterThanOrEqual(10);
      // Kickers well apart, with slope between them.
      expect(pieces[k.first].z0 - lastEnd).toBeGreaterThan(60);
      lastEnd = lip.z1 + 30;
    }
  });
});

/** The drop-off: its face (the first piece steeper than 45 degrees down) and its landing (the
 *  first piece after it no steeper than 30 degrees). */
function drop(line: [number, number][]) {
  const pieces = piecesOf(line);
  const first = pieces.findIndex((p) => p.slope < -45);
  const landing = pieces.findIndex((p, i) => i > first && p.slope >= -30 - 1e-9);
  return { pieces, first, landing };
}

describe('the drop-off', () => {
  const s = scene('ride-dropoff');
  const line = centreLine(s);
  const { pieces, first, landing } = drop(line);

  it('leads a shallow slope over a 2-4 m drop onto a 25-30 degree landing into a steeper slope', () => {
    expect(first).toBeGreaterThan(0);
    // The approach: at least 200 m of shallow slope (under 8 degrees) before the lip, right up to it.
    const approach = pieces.slice(0, first).filter((p) => p.slope < 0 && p.slope > -8);
    expect(approach.reduce((sum, p) => sum + p.length, 0)).toBeGreaterThan(200);
    expect(pieces[first - 1].slope).toBeGreaterThan(-8); // a sharp lip
    // The lip over the top of the landing: the drop.
    const height = pieces[first].y0 - pieces[landing].y0;
    expect(height).toBeGreaterThanOrEqual(2);
    expect(height).toBeLessThanOrEqual(4);
    expect(pieces[landing].z0 - pieces[first].z0).toBeLessThan(5); // steep all the way down
    // The landing: at least 20 m of 25-30 degrees.
    let end = landing;
    while (pieces[end + 1].slope <= -25 + 1e-6) end++;
    expect(pieces.slice(landing, end + 1).every((p) => p.slope >= -30 - 1e-9)).toBe(true);
    expect(pieces.slice(landing, end + 1).reduce((sum, p) => sum + p.length, 0)).toBeGreaterThanOrEqual(20);
    // The steeper slope below: at least 100 m at least 5 degrees steeper than the approach.
    const approachSlope = pieces[first - 1].slope;
    const steeper = pieces.slice(end + 1).filter((p) => p.slope < approachSlope - 5 && p.slope > -25);
    expect(steeper.reduce((sum, p) => sum + p.length, 0)).toBeGreaterThan(100);
  });
});

describe('a crouched rider', () => {
  // Where each terrain's first part ends: the first kicker's foot, the drop's lip (flags: the run-out).
  const firstFeature: Record<Id, (line: [number, number][]) => number> = {
    'ride-flags': (line) => piecesOf(line).find((p) => p.z0 > 50 && p.slope > -3)!.z0,
    'ride-ramps': (line) => { const c = climbs(line); return c.pieces[c.kickers[0].first].z0; },
    'ride-dropoff': (line) => { const d = drop(line); return d.pieces[d.first].z0; },
  };

  for (const id of IDS) {
    it(`${id}: glides 20 s down the first part from the start with crouch pressed at t = 0, only the board on the snow`, async () => {
      const b = await bundle(id);
      const core = await newCore(b);
      const { character: c, palette, scene: sc } = b;
      core.apply(resolveAction(palette.action('crouch')!, 0.5, 0.5, c));
      const board = c.bodyIndex('board');
      let otherTouch = -1, boardSteps = 0, active = 0;
      const steps = Math.round(20 / core.dt);
      for (let k = 0; k < steps; k++) {
        core.step(1);
        const mask = core.touchingMask;
        if (otherTouch < 0 && (mask & ~(1 << board)) !== 0) otherTouch = core.time;
        if (mask & (1 << board)) boardSteps++;
        if (core.stabilizer().active) active++;
      }
      expect(core.blownUp).toBe(false);
      expect(otherTouch, `a body other than the board touched the snow at t = ${otherTouch.toFixed(2)} s`).toBe(-1);
      expect(boardSteps).toBeGreaterThan(0.98 * steps); // gliding, not flying
      expect(active).toBeGreaterThan(0.98 * steps); // the stabilizer on, as the scene says
      const st = new Float64Array(core.bodyCount * 13);
      core.readState(st);
      const [x, , z] = st.slice(13 * board, 13 * board + 3);
      const speed = Math.hypot(...st.slice(13 * board + 7, 13 * board + 10));
      const line = centreLine(sc);
      // Well down the run, still on its first part and between the walls, moving.
      expect(z).toBeGreaterThan(100);
      expect(z).toBeLessThan(firstFeature[id](line));
      expect(Math.abs(x)).toBeLessThan(15 + 3.3);
      expect(speed).toBeGreaterThan(8);
      // No further than the point mass of the run-time estimate gets in 20 s: that estimate is on the short side.
      const mass = c.bodies.reduce((sum, bd) => sum + bd.mass, 0);
      expect(z).toBeLessThan(zAtTime(pointMass(line, sc.placements.start.position[2], sc.contactMaterials[0].along, mass).at, 20));
    });
  }
});
