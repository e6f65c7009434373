// Shared helpers for the browser tests.
import { execFileSync } from 'node:child_process';
import { expect, type Page } from '@playwright/test';

export const PRESET = 'public/models/motions/dive-101b.json';
export const HASH_RE = /^[0-9a-f]{16}$/;

export interface Info {
  ready: boolean;
  time: number;
  events: { t: number; action: string; x: number; y: number }[];
  finishedHash: string | null;
  framesRendered: number;
  segmentCount: number;
  playing: boolean;
  lastError: string | null;
}

export async function info(page: Page): Promise<Info> {
  return page.evaluate(() => {
    const a = window.__airtime!;
    return {
      ready: a.ready, time: a.time, events: a.events, finishedHash: a.finishedHash,
      framesRendered: a.framesRendered, segmentCount: a.segmentCount, playing: a.playing, lastError: a.lastError,
    };
  });
}

/** Opens the page and waits until the worker reported ready and a few frames were drawn. */
export async function openApp(page: Page): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/');
  await page.waitForFunction(() => window.__airtime?.ready === true, null, { timeout: 30_000 });
  await page.waitForFunction(() => (window.__airtime?.framesReceived ?? 0) >= 1 && window.__airtime!.framesRendered >= 1, null, { timeout: 30_000 });
  // Two animation frames later the received poses have been drawn (the view redraws only on change).
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  expect(errors, 'uncaught page errors').toEqual([]);
}

/** The headless CLI's result for a motion file (the determinism reference). */
export function cliSim(file: string): { stateHash: string; entryCost?: number; steps: number } {
  const out = execFileSync(process.execPath, ['bin/airtime.mjs', 'sim', file], { encoding: 'utf8', timeout: 60_000 });
  return JSON.parse(out.trim().split('\n').pop()!);
}

/** Chooses the preset 101B in the motion list (which loads and plays it). */
export async function choosePreset(page: Page): Promise<void> {
  const select = page.locator('#motion-select');
  const label = await select.locator('option', { hasText: '101B' }).first().textContent();
  await select.selectOption({ label: label! });
}

/** Opens the page and plays the preset 101B to its end (the take is simulated, the page paused). */
export async function playPreset(page: Page): Promise<void> {
  await openApp(page);
  await choosePreset(page);
  await expect.poll(async () => (await info(page)).playing, { timeout: 60_000 }).toBe(false);
}

export async function waitForHash(page: Page, timeout = 120_000): Promise<string> {
  await expect(page.locator('#state-hash')).toHaveText(HASH_RE, { timeout });
  return (await page.locator('#state-hash').textContent())!.trim();
}

export async function takeHash(page: Page): Promise<string | null> {
  return page.evaluate(() => window.__airtime!.takeHash);
}

/** Waits until the page has a fully simulated take whose hash differs from `not`; returns it. */
export async function nextTake(page: Page, not: string | null = null, timeout = 60_000): Promise<string> {
  await expect.poll(async () => {
    const h = await takeHash(page);
    return h !== null && h !== not;
  }, { timeout }).toBe(true);
  return (await takeHash(page))!;
}

/** The timeline markers' times, in order. */
export async function markerTimes(page: Page): Promise<number[]> {
  return page.locator('.marker').evaluateAll((els) => els.map((e) => Number(e.getAttribute('data-t'))));
}

/** The page x (CSS px) of take time `t` on the timeline of a take `duration` s long, and its y for a click on the track. */
export async function timelinePoint(page: Page, t: number, duration: number): Promise<{ x: number; y: number; pxPerS: number }> {
  const svg = (await page.locator('.timeline-svg').boundingBox())!;
  const pxPerS = (svg.width - 28) / duration;
  return { x: svg.x + 14 + t * pxPerS, y: svg.y + 90, pxPerS };
}

/** The CLI's `optimize` for one event of a motion file: every sample's cost and the best. */
export function cliOptimize(file: string, event: number, range: number, samples: number):
  { samples: { t: number; cost: number | null }[]; previous: { t: number; cost: number | null }; best: { t: number; cost: number } | null } {
  const out = execFileSync(process.execPath, ['bin/airtime.mjs', 'optimize', file, '--event', String(event), '--range', String(range), '--samples', String(samples)], { encoding: 'utf8', timeout: 120_000 });
  return JSON.parse(out.trim().split('\n').pop()!);
}
