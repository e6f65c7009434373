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

export async function waitForHash(page: Page, timeout = 120_000): Promise<string> {
  await expect(page.locator('#state-hash')).toHaveText(HASH_RE, { timeout });
  return (await page.locator('#state-hash').textContent())!.trim();
}
