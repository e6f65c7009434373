// Exports from the page (issue 12, item 4), each read back: the glTF with three.js's GLTFLoader,
// the BVH by its hierarchy and frame count, the trajectory against the CLI's for the same motion
// (the same bytes), the CSV by its rows, and the video by its type and a duration above zero.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { AnimationClip, Object3D } from 'three';
import { playPreset } from './helpers';

// GLTFLoader runs here in Node, where fetch reads the file's embedded buffers; its loader reports
// progress with the browser's ProgressEvent.
(globalThis as { ProgressEvent?: unknown }).ProgressEvent ??= class ProgressEvent extends Event {
  readonly lengthComputable: boolean;
  readonly loaded: number;
  readonly total: number;
  constructor(type: string, init: { lengthComputable?: boolean; loaded?: number; total?: number } = {}) {
    super(type);
    this.lengthComputable = init.lengthComputable ?? false;
    this.loaded = init.loaded ?? 0;
    this.total = init.total ?? 0;
  }
};

async function exportAs(page: Page, format: string): Promise<{ name: string; path: string }> {
  if (await page.locator('#export-panel').isHidden()) await page.locator('#btn-exports').click();
  const download = page.waitForEvent('download', { timeout: 120_000 });
  await page.locator(`#export-panel [data-export="${format}"]`).click();
  const d = await download;
  return { name: d.suggestedFilename(), path: (await d.path())! };
}

test('glTF, BVH, trajectory and CSV of the 101B take: each reads back, and the trajectory is the CLI\'s to the byte', async ({ page }, info) => {
  test.setTimeout(180_000);
  await playPreset(page);
  const traj = await exportAs(page, 'json');
  expect(traj.name).toMatch(/\.trajectory\.json$/);
  const text = readFileSync(traj.path, 'utf8');
  const cliOut = info.outputPath('cli.trajectory.json');
  execFileSync(process.execPath, ['bin/airtime.mjs', 'sim', 'public/models/motions/dive-101b.json', '--trajectory', cliOut], { timeout: 60_000 });
  expect(text).toBe(readFileSync(cliOut, 'utf8'));
  const doc = JSON.parse(text) as { dt: number; bodies: { name: string }[]; frames: { t: number; bodies: number[][] }[] };

  const csv = readFileSync((await exportAs(page, 'csv')).path, 'utf8').trim().split('\n');
  expect(csv.length).toBe(doc.frames.length + 1);
  expect(csv[0].split(',')[1]).toBe('pelvis.px');

  const bvh = readFileSync((await exportAs(page, 'bvh')).path, 'utf8');
  expect(bvh.startsWith('HIERARCHY\nROOT pelvis')).toBe(true);
  expect(bvh.match(/^\s*(ROOT|JOINT) (\S+)/gm)!.map((l) => l.trim().split(' ')[1]).sort()).toEqual(doc.bodies.map((b) => b.name).sort());
  expect(Number(/Frames: (\d+)/.exec(bvh)![1])).toBe(doc.frames.length);
  const motionLines = bvh.split('MOTION\n')[1].trim().split('\n').slice(2);
  expect(motionLines.length).toBe(doc.frames.length);

  const gltfFile = await exportAs(page, 'gltf');
  expect(gltfFile.name).toMatch(/\.gltf$/);
  const gltf = await new Promise<{ scene: Object3D; animations: AnimationClip[] }>((resolve, reject) =>
    new GLTFLoader().parse(readFileSync(gltfFile.path, 'utf8'), '', (g) => resolve(g as never), reject));
  const names: string[] = [];
  gltf.scene.traverse((o) => { if (doc.bodies.some((b) => b.name === o.name)) names.push(o.name); });
  expect(names.sort()).toEqual(doc.bodies.map((b) => b.name).sort());
  expect(gltf.animations).toHaveLength(1);
  const clip = gltf.animations[0];
  expect(clip.tracks).toHaveLength(2 * doc.bodies.length);
  expect(clip.duration).toBeCloseTo(doc.frames.at(-1)!.t - doc.frames[0].t, 3);
  // The pelvis's path in the clip is the trajectory's.
  const track = clip.tracks.find((t) => t.name === 'pelvis.position')!;
  expect(track.times.length).toBe(doc.frames.length);
  const k = Math.floor(doc.frames.length / 2);
  expect(Array.from(track.values.slice(3 * k, 3 * k + 3))).toEqual(doc.frames[k].bodies[0].slice(0, 3).map(Math.fround));
});

test('video: the take plays from the start and comes back as WebM with a duration', async ({ page }) => {
  test.setTimeout(180_000);
  await playPreset(page);
  const video = await exportAs(page, 'video');
  expect(video.name).toMatch(/\.webm$/);
  const bytes = readFileSync(video.path);
  // WebM is Matroska: the EBML magic number first.
  expect([...bytes.subarray(0, 4)]).toEqual([0x1a, 0x45, 0xdf, 0xa3]);
  // Played back on a blank page (the app's Content-Security-Policy allows no blob: media).
  const blank = await page.context().newPage();
  const duration = await blank.evaluate(async (b64) => {
    const data = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const v = document.createElement('video');
    v.muted = true;
    v.src = URL.createObjectURL(new Blob([data], { type: 'video/webm' }));
    const wait = (what: string, ms: number) => new Promise((resolve, reject) => {
      v.addEventListener(what, resolve, { once: true });
      setTimeout(() => reject(new Error(`no ${what} after ${ms} ms (readyState ${v.readyState}, error ${v.error?.code ?? 'none'} ${v.error?.message ?? ''})`)), ms);
    });
    await wait('loadedmetadata', 20_000);
    // MediaRecorder's WebM has no duration in its header: seeking far makes the browser find it.
    if (!Number.isFinite(v.duration)) {
      v.currentTime = 1e6;
      await wait('durationchange', 20_000);
    }
    return v.duration;
  }, bytes.toString('base64'));
  expect(duration).toBeGreaterThan(1);
  expect((await page.evaluate(() => window.__airtime!.playing))).toBe(false);
});
