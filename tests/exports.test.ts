// Exports of a take (web/src/exports/): the trajectory document the CLI and the page write, its CSV,
// and BVH, each read back: the CSV's numbers are the document's, and the BVH's hierarchy and frames,
// run through forward kinematics, put every joint where the simulation had it.
import { describe, expect, it } from 'vitest';
import { bvh } from '../web/src/exports/bvh';
import { trajectoryCsv, trajectoryDocument, type TrajectoryDoc } from '../web/src/exports/trajectory';
import { loadSceneBundle, type SceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { runMotion } from '../web/src/sim/runMotion';
import { loadMotion, newCore } from './helpers';

type Q = [number, number, number, number];
const mul = (a: Q, b: Q): Q => [a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1], a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0], a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3], a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]];
const rot = (q: Q, v: number[]): number[] => {
  const p = mul(mul(q, [v[0], v[1], v[2], 0]), [-q[0], -q[1], -q[2], q[3]]);
  return [p[0], p[1], p[2]];
};
const axis = (a: number[], deg: number): Q => {
  const h = (deg * Math.PI) / 360;
  return [a[0] * Math.sin(h), a[1] * Math.sin(h), a[2] * Math.sin(h), Math.cos(h)];
};

interface Joint { name: string; offset: number[]; channels: string[]; children: Joint[] }

/** A small BVH reader: the hierarchy (names, offsets, channels) and the frames' values. */
function readBvh(text: string): { root: Joint; frames: number[][]; frameTime: number; count: number } {
  const tokens = text.split(/\s+/).filter(Boolean);
  let i = 0;
  const next = () => tokens[i++];
  expect(next()).toBe('HIERARCHY');
  const joint = (): Joint => {
    const kind = next();
    const name = kind === 'End' ? (next(), 'end') : next();
    expect(next()).toBe('{');
    const j: Joint = { name, offset: [], channels: [], children: [] };
    for (;;) {
      const t = next();
      if (t === 'OFFSET') j.offset = [Number(next()), Number(next()), Number(next())];
      else if (t === 'CHANNELS') {
        const n = Number(next());
        for (let k = 0; k < n; k++) j.channels.push(next());
      } else if (t === 'JOINT' || t === 'End') {
        i--;
        j.children.push(joint());
      } else if (t === '}') return j;
      else throw new Error(`unexpected ${t}`);
    }
  };
  expect(tokens[i]).toBe('ROOT');
  const root = joint();
  expect(next()).toBe('MOTION');
  expect(next()).toBe('Frames:');
  const count = Number(next());
  expect([next(), next()]).toEqual(['Frame', 'Time:']);
  const frameTime = Number(next());
  const width = (function channels(j: Joint): number { return j.channels.length + j.children.reduce((s, c) => s + channels(c), 0); })(root);
  const frames: number[][] = [];
  while (i < tokens.length) frames.push(tokens.slice(i, (i += width)).map(Number));
  return { root, frames, frameTime, count };
}

/** World positions (m) of every joint of a BVH frame by forward kinematics. */
function jointPositions(root: Joint, values: number[]): Map<string, number[]> {
  const out = new Map<string, number[]>();
  let k = 0;
  const walk = (j: Joint, at: number[], turn: Q) => {
    let p = at.map((v, n) => v + rot(turn, j.offset)[n] / 100);
    let q = turn;
    for (const c of j.channels) {
      const v = values[k++];
      if (c === 'Xposition') p = [v / 100, p[1], p[2]];
      else if (c === 'Yposition') p = [p[0], v / 100, p[2]];
      else if (c === 'Zposition') p = [p[0], p[1], v / 100];
      else q = mul(q, axis(c === 'Xrotation' ? [1, 0, 0] : c === 'Yrotation' ? [0, 1, 0] : [0, 0, 1], v));
    }
    if (j.name !== 'end') out.set(j.name, p);
    for (const c of j.children) walk(c, p, q);
  };
  walk(root, [0, 0, 0], [0, 0, 0, 1]);
  return out;
}

async function run(sceneId: string, file: string): Promise<{ bundle: SceneBundle; doc: TrajectoryDoc; steps: number }> {
  const bundle = await loadSceneBundle(nodeReader, sceneId);
  const core = await newCore(bundle);
  const result = runMotion(core, loadMotion(file), { trajectory: true });
  return { bundle, doc: trajectoryDocument(bundle, result), steps: result.steps };
}

describe('exports of a take', async () => {
  const dive = await run('platform-5m', 'motions/dive-101b.json');

  it('the trajectory has a frame every 10 ms, and its CSV holds the same numbers', () => {
    const { doc, steps } = dive;
    expect(doc.frames.length).toBe(Math.floor(steps / 5) + 1);
    expect(doc.dt).toBe(0.01);
    const rows = trajectoryCsv(doc).trim().split('\n').map((r) => r.split(','));
    expect(rows.length).toBe(doc.frames.length + 1);
    expect(rows[0].slice(0, 3)).toEqual(['t', 'pelvis.px', 'pelvis.py']);
    expect(rows[0].length).toBe(1 + 13 * doc.bodies.length + 1);
    const f = 150;
    const col = rows[0].indexOf('torso.wz');
    expect(Number(rows[f + 1][col])).toBe(doc.frames[f].bodies[1][12]);
    expect(Number(rows[f + 1][0])).toBe(doc.frames[f].t);
  });

  for (const [sceneId, file] of [['platform-5m', 'motions/dive-101b.json'], ['aerials-site', 'motions/aerial-bL.json'], ['halfpipe-18ft', null]] as const) {
    it(`BVH of ${sceneId}: the hierarchy is the character's, one frame per sample, and every joint lands where the simulation had it`, async () => {
      const { bundle, doc } = file ? (sceneId === 'platform-5m' ? dive : await run(sceneId, file)) : await runEmpty(sceneId);
      const c = bundle.character;
      const parsed = readBvh(bvh(c, doc));
      expect(parsed.count).toBe(doc.frames.length);
      expect(parsed.frames.length).toBe(doc.frames.length);
      expect(parsed.frameTime).toBe(doc.dt);
      const names: string[] = [];
      (function all(j: Joint) { if (j.name !== 'end') names.push(j.name); j.children.forEach(all); })(parsed.root);
      expect(names.sort()).toEqual(c.bodies.map((b) => b.name).sort());
      // Every joint's anchor, carried by its child body's pose, against the BVH's forward kinematics.
      let worst = 0;
      for (const f of [0, Math.floor(doc.frames.length / 2), doc.frames.length - 1]) {
        const at = jointPositions(parsed.root, parsed.frames[f]);
        for (const j of c.joints) {
          if (c.joints.find((o) => o.child === j.child) !== j) continue; // a loop's second joint is not in the tree
          const i = c.bodyIndex(j.child), b = c.bodies[i], s = doc.frames[f].bodies[i];
          const q0 = b.quaternion as Q, q: Q = [s[3], s[4], s[5], s[6]];
          const local = rot([-q0[0], -q0[1], -q0[2], q0[3]], j.anchor.map((v, n) => v - b.com[n]));
          const want = rot(q, local).map((v, n) => v + s[n]);
          const got = at.get(j.child)!;
          worst = Math.max(worst, Math.hypot(got[0] - want[0], got[1] - want[1], got[2] - want[2]));
        }
      }
      // Within a few millimetres: the joints' own constraint error, and the file's 6 decimals.
      expect(worst).toBeLessThan(0.005);
    });
  }
});

async function runEmpty(sceneId: string) {
  const bundle = await loadSceneBundle(nodeReader, sceneId);
  const core = await newCore(bundle);
  const result = runMotion(core, { format: 'airtime-motion', version: 1, scene: sceneId, name: 'empty', events: [], duration: 2 } as never, { trajectory: true });
  return { bundle, doc: trajectoryDocument(bundle, result), steps: result.steps };
}
