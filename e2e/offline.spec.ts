// Offline (issue 11, item 8): after the first visit the service worker (vite-plugin-pwa's Workbox
// build) holds the app, the wasm, the workers and every model file, so with the browser context
// offline the page reloads, a preset from another sport loads and plays to the CLI's hash, and a
// timing optimization runs on the worker pool. The manifest makes the site installable.
import { execFileSync } from 'node:child_process';
import { expect, test } from '@playwright/test';
import { openApp, waitForHash } from './helpers';

test('once visited, the site works offline: reload, a preset of another sport, and an optimization', async ({ page, context }) => {
  test.setTimeout(240_000);
  await openApp(page);
  // The service worker is installed, has cached everything, and controls the page.
  await page.evaluate(async () => { await navigator.serviceWorker.ready; });
  await page.reload();
  await page.waitForFunction(() => window.__airtime?.ready === true, null, { timeout: 30_000 });
  expect(await page.evaluate(() => !!navigator.serviceWorker.controller)).toBe(true);
  const manifest = await page.evaluate(async () => {
    const href = document.querySelector('link[rel="manifest"]')?.getAttribute('href');
    return href ? (await fetch(href)).json() : null;
  });
  expect(manifest).toMatchObject({ name: 'Airtime', display: 'standalone' });
  expect(manifest.icons.length).toBeGreaterThan(0);

  await context.setOffline(true);
  expect(await page.evaluate(() => fetch('https://example.com/').then(() => 'online', () => 'offline'))).toBe('offline');
  await page.reload();
  await page.waitForFunction(() => window.__airtime?.ready === true, null, { timeout: 30_000 });
  // A preset of another sport: its scene, character, palette and motion files come from the cache.
  const cli = JSON.parse(execFileSync(process.execPath, ['bin/airtime.mjs', 'sim', 'public/models/motions/aerial-bL.json'], { encoding: 'utf8' }).trim());
  await page.keyboard.press('g');
  await page.locator('.gallery-item[data-code="bL"][data-scene="aerials-site"]').click();
  expect(await waitForHash(page)).toBe(cli.stateHash);
  expect(await page.evaluate(() => window.__airtime!.lastError)).toBeNull();
  // The optimizer's workers start from the cache too: a short sweep of the landing's time.
  await page.locator('.marker[data-action="landing"]').click();
  await page.locator('#opt-samples').fill('5');
  await page.locator('#opt-range').fill('0.05');
  await page.locator('#btn-optimize').click();
  await expect(page.locator('.curve-point')).toHaveCount(5, { timeout: 120_000 });
  await expect.poll(() => page.evaluate(() => window.__airtime!.optimizing), { timeout: 120_000 }).toBe(false);
  expect(await page.evaluate(() => window.__airtime!.lastError)).toBeNull();
  await context.setOffline(false);
});
