// The splash the view draws at a water entry (analysis/waterSplash.ts, render/WaterSplash.ts): read
// from real runs of the 5 m platform, a clean entry throws a small splash and a flat one a big one,
// and the drawn spray is a pure function of the playhead.
import { describe, expect, it } from 'vitest';
import { waterSplash, type Splash } from '../web/src/analysis/waterSplash';
import { loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { splashLook, splashSize, WaterSplash } from '../web/src/render/WaterSplash';
import { durationSteps } from '../web/src/sim/runMotion';
import { Take } from '../web/src/sim/Take';
import { loadMotion, newCore, platformBundle } from './helpers';

describe('the water entry splash', async () => {
  const bundle = await platformBundle();
  const core = await newCore(bundle);
  const entry = (file: string, dropLast = false): Splash => {
    const m = loadMotion(file);
    const take = new Take(core, durationSteps(core, m));
    take.simulate(dropLast ? m.events.slice(0, -1) : m.events);
    return waterSplash(bundle, take.record())!;
  };
  // 101C as shipped rips in vertically; without its last event (the extension) it lands in its tuck.
  const clean = entry('motions/dive-101c.json');
  const flat = entry('motions/dive-101c.json', true);

  it('is read from the run: when, where, how fast and at what angle the diver went in', () => {
    expect(clean.time).toBeGreaterThan(2);
    expect(clean.time).toBeLessThan(3.5);
    // Out over the pool, in front of the platform (its front edge at z = 0), inside the pool's walls.
    const pool = bundle.scene.water!.extent!;
    expect(clean.point[2]).toBeGreaterThan(0.5);
    expect(clean.point[2]).toBeLessThan(pool.z[1]);
    expect(Math.abs(clean.point[0])).toBeLessThan(1);
    expect(clean.point[1]).toBe(0);
    // A fall of about 5.5 m: sqrt(2 g h) is about 10.4 m/s.
    expect(clean.speed).toBeGreaterThan(9);
    expect(clean.speed).toBeLessThan(11.5);
    expect(clean.angle).toBeLessThan(10);
    expect(flat.angle).toBeGreaterThan(45);
  });

  it('is small for a clean entry and big for a flat one', () => {
    expect(splashSize(clean)).toBeLessThan(0.15);
    expect(splashSize(flat)).toBeGreaterThan(0.6);
    const c = splashLook(clean), f = splashLook(flat);
    expect(f.drops).toBeGreaterThan(3 * c.drops);
    // The spray's height: a low boil against a crown above a metre.
    expect(c.rise).toBeLessThan(0.2);
    expect(f.rise).toBeGreaterThan(1);
  });

  it('is drawn from the playhead alone: hidden before the entry, the same spray at the same time', () => {
    const view = new WaterSplash();
    view.set(flat);
    view.showAt(flat.time - 0.01);
    expect(view.object.visible).toBe(false);
    view.showAt(flat.time + 0.3);
    expect(view.object.visible).toBe(true);
    const drops = view.object.userData.drops as number;
    expect(drops).toBeGreaterThan(50);
    const points = view.object.children[0] as unknown as { geometry: { getAttribute(n: string): { array: Float32Array } } };
    const first = Float32Array.from(points.geometry.getAttribute('position').array.subarray(0, 3 * drops));
    view.showAt(flat.time + 1.1); // scrub on, then back
    view.showAt(flat.time + 0.3);
    expect(view.object.userData.drops).toBe(drops);
    expect(Float32Array.from(points.geometry.getAttribute('position').array.subarray(0, 3 * drops))).toEqual(first);
    // Every drop is above the water, around the entry point.
    for (let i = 0; i < drops; i++) {
      expect(first[3 * i + 1]).toBeGreaterThan(0);
      expect(Math.hypot(first[3 * i], first[3 * i + 2])).toBeLessThan(3);
    }
    view.set(clean);
    view.showAt(clean.time + 0.3);
    expect(view.object.userData.drops).toBeLessThan(drops / 3);
    view.showAt(clean.time + 10);
    expect(view.object.visible).toBe(false);
  });

  it('is none where there is no water, and none for a run that never goes in', async () => {
    const aerials = await loadSceneBundle(nodeReader, 'aerials-site');
    const n = aerials.character.bodies.length;
    const dry = { dt: 0.002, steps: 100, bodyCount: n, stride: 7, pose: () => new Float32Array(n * 7).fill(1), touching: () => 0 };
    expect(waterSplash(aerials, dry)).toBeNull();
    const above = { ...dry, bodyCount: bundle.character.bodies.length, pose: () => new Float32Array(bundle.character.bodies.length * 7).fill(1) };
    expect(waterSplash(bundle, above)).toBeNull();
  });
});
