// The drawn character (render/Figure.ts): one skinned surface over the rigid links, read from the
// character files' looks. Built in Node (three.js geometry needs no WebGL).
import { describe, expect, it } from 'vitest';
import { loadSceneBundle } from '../web/src/model/bundle';
import type { CharacterDef } from '../web/src/model/character';
import { nodeReader } from '../web/src/model/nodeReader';
import { Figure, figureGeometry } from '../web/src/render/Figure';
import { platformBundle } from './helpers';

/** Vertex i of body b's part: its bind position, its colour, its weights. */
function verticesOf(character: CharacterDef) {
  const g = figureGeometry(character);
  const pos = g.getAttribute('position'), col = g.getAttribute('color'), si = g.getAttribute('skinIndex'), sw = g.getAttribute('skinWeight');
  return Array.from({ length: pos.count }, (_, i) => ({
    p: [pos.getX(i), pos.getY(i), pos.getZ(i)],
    c: [col.getX(i), col.getY(i), col.getZ(i)],
    bones: [si.getX(i), si.getY(i), si.getZ(i), si.getW(i)],
    weights: [sw.getX(i), sw.getY(i), sw.getZ(i), sw.getW(i)],
  }));
}

describe('the drawn character', async () => {
  const diver = (await platformBundle()).character;
  const skier = (await loadSceneBundle(nodeReader, 'aerials-site')).character;
  const boarder = (await loadSceneBundle(nodeReader, 'halfpipe-18ft')).character;

  it('is one surface whose every vertex follows at most four bodies, with weights summing to 1', () => {
    for (const c of [diver, skier, boarder]) {
      const vs = verticesOf(c);
      expect(vs.length).toBeGreaterThan(3000);
      for (const v of vs) {
        expect(v.weights.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 5);
        for (const b of v.bones) expect(b).toBeLessThan(c.bodies.length);
        // A vertex's own body keeps the largest share.
        expect(v.weights[0]).toBeGreaterThanOrEqual(0.4 - 1e-6);
      }
      // Equipment is drawn rigid, not in the skin.
      const equipment = c.bodies.flatMap((b, i) => (b.look?.part === 'equipment' ? [i] : []));
      for (const v of vs) for (let k = 0; k < 4; k++) if (v.weights[k] > 0) expect(equipment).not.toContain(v.bones[k]);
    }
  });

  it('blends across each joint: vertices near the knee follow both thigh and shank, far ones one body', () => {
    const vs = verticesOf(diver);
    const thigh = diver.bodyIndex('thigh_l'), shank = diver.bodyIndex('shank_l');
    const knee = diver.joints.find((j) => j.name === 'knee_l')!.anchor;
    // The ring of the thigh's surface level with the knee's centre.
    const near = vs.filter((v) => Math.abs(v.p[1] - knee[1]) < 0.015 && Math.hypot(v.p[0] - knee[0], v.p[2] - knee[2]) < 0.08 && v.bones[0] === thigh);
    expect(near.length).toBeGreaterThan(5);
    for (const v of near) expect(v.weights[v.bones.indexOf(shank)]).toBeGreaterThan(0.2);
    // Mid-thigh, away from both the knee and the hip: the thigh's alone.
    const hip = diver.joints.find((j) => j.name === 'hip_l')!.anchor;
    const far = vs.filter((v) => v.bones[0] === thigh && v.p[1] > knee[1] + 0.1 && v.p[1] < hip[1] - 0.12);
    expect(far.length).toBeGreaterThan(20);
    for (const v of far) expect(v.weights[0]).toBe(1);
  });

  it('reaches every joint it draws: no gap between two segments in the zero pose', () => {
    const vs = verticesOf(diver);
    for (const j of diver.joints) {
      for (const body of [j.parent, j.child]) {
        const i = diver.bodyIndex(body);
        const nearest = Math.min(...vs.filter((v) => v.bones[0] === i).map((v) => Math.hypot(v.p[0] - j.anchor[0], v.p[1] - j.anchor[1], v.p[2] - j.anchor[2])));
        // Within the thinner body's radius of the anchor: the two parts overlap there.
        expect(nearest, `${body} at ${j.name}`).toBeLessThan(0.075);
      }
    }
  });

  it('has hands past the wrist and feet heel to toe, inside the reach of the physics shapes', () => {
    const vs = verticesOf(diver);
    const lowest = (name: string) => Math.min(...vs.filter((v) => v.bones[0] === diver.bodyIndex(name)).map((v) => v.p[1]));
    const forearm = diver.bodies[diver.bodyIndex('forearm_l')];
    const capsuleEnd = forearm.com[1] - (forearm.shape.type === 'capsule' ? forearm.shape.length / 2 + forearm.shape.radius : 0);
    // The hand ends within a few centimetres of the capsule's end, below the elbow's forearm.
    expect(lowest('forearm_l')).toBeGreaterThan(capsuleEnd - 0.05);
    expect(lowest('forearm_l')).toBeLessThan(capsuleEnd + 0.01);
    // The foot's sole is flat on the ground plane of the zero pose (y = 0), toes ahead of the ankle.
    expect(lowest('foot_l')).toBeCloseTo(0, 2);
    const foot = vs.filter((v) => v.bones[0] === diver.bodyIndex('foot_l'));
    expect(Math.max(...foot.map((v) => v.p[2]))).toBeGreaterThan(0.18);
  });

  it('differs left from right, so a twist reads, and has hair at the back of the head', () => {
    for (const c of [diver, skier, boarder]) {
      const vs = verticesOf(c);
      const torso = c.bodyIndex('torso');
      const colourAt = (side: 1 | -1) => vs.filter((v) => v.bones[0] === torso && side * (v.p[0] - c.bodies[torso].com[0]) > 0.15).map((v) => v.c.join(','));
      expect(new Set(colourAt(1))).not.toEqual(new Set(colourAt(-1)));
    }
    const vs = verticesOf(diver);
    const head = diver.bodies[diver.bodyIndex('head')];
    const headVs = vs.filter((v) => v.bones[0] === diver.bodyIndex('head'));
    const back = headVs.filter((v) => v.p[2] < head.com[2] - 0.07), face = headVs.filter((v) => v.p[2] > head.com[2] + 0.08 && v.p[1] < head.com[1]);
    expect(back.length).toBeGreaterThan(10);
    expect(face.length).toBeGreaterThan(5);
    expect(new Set(back.map((v) => v.c.join(',')))).not.toEqual(new Set(face.map((v) => v.c.join(','))));
  });

  it('is posed by its bones: one per body, named after it, equipment carried rigidly', () => {
    const f = new Figure(skier, 'segment');
    expect(f.bones.map((b) => b.userData.segment)).toEqual(skier.bodies.map((b) => b.name));
    const ski = f.bones[skier.bodyIndex('ski_l')];
    expect(ski.children.map((m) => m.name)).toEqual(['segment:equipment:ski_l']);
    const poses = new Float32Array(skier.bodies.length * 7);
    skier.bodies.forEach((b, i) => poses.set([b.com[0] + 1, b.com[1], b.com[2] + 2, 0, 0, 0, 1], i * 7));
    f.pose(poses, poses, 1);
    expect(f.bones[0].position.toArray()).toEqual([skier.bodies[0].com[0] + 1, skier.bodies[0].com[1], skier.bodies[0].com[2] + 2].map((v) => Math.fround(v)));
    f.dispose();
  });
});
