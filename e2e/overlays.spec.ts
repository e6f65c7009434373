// The physics overlays (issue 12, item 1) on the real page: off by default and drawing nothing; on,
// mid-flight, the centre of mass's path so far, the flight's parabola, the angular momentum (about
// the somersault axis, its size the flight's), and four onion skins; off again, gone.
import { expect, test } from '@playwright/test';
import { info, playPreset } from './helpers';

const overlays = (page: import('@playwright/test').Page) => page.evaluate(() => window.__airtime!.overlays!);

test('overlays: centre-of-mass path, parabola, angular momentum and onion skins, each a toggle', async ({ page }) => {
  test.setTimeout(120_000);
  await playPreset(page);
  expect(await overlays(page)).toMatchObject({ comPoints: 0, parabola: false, momentum: 0, onions: 0 });
  for (const k of ['com', 'parabola', 'momentum', 'onion']) {
    await page.locator(`#overlay-bar [data-overlay="${k}"]`).click();
    await expect(page.locator(`#overlay-bar [data-overlay="${k}"]`)).toHaveAttribute('aria-pressed', 'true');
  }
  // Mid-flight: 101B leaves the platform at about 1.6 s and reaches the water at about 2.7 s.
  await page.locator('#viewport').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Home');
  for (let i = 0; i < 14; i++) await page.keyboard.press('Shift+ArrowRight'); // 14 x 10 frames of 16 ms = 2.24 s
  await expect.poll(async () => (await info(page)).time).toBeGreaterThan(2.2);
  await expect.poll(async () => (await overlays(page)).parabola).toBe(true);
  const o = await overlays(page);
  // The path so far: a sample every 10 ms up to the playhead.
  expect(o.comPoints).toBeGreaterThan(215);
  expect(o.comPoints).toBeLessThan(232);
  // A forward dive's somersault: tens of kg m²/s.
  expect(o.momentum).toBeGreaterThan(10);
  expect(o.momentum).toBeLessThan(100);
  expect(o.onions).toBe(4);
  // Back on the platform (before take-off): no flight, so no parabola; the path is short.
  await page.keyboard.press('Home');
  await page.keyboard.press('Shift+ArrowRight');
  await expect.poll(async () => (await overlays(page)).parabola).toBe(false);
  expect((await overlays(page)).comPoints).toBeLessThan(20);
  // All off: nothing drawn.
  for (const k of ['com', 'parabola', 'momentum', 'onion']) await page.locator(`#overlay-bar [data-overlay="${k}"]`).click();
  await expect.poll(async () => await overlays(page)).toMatchObject({ comPoints: 0, parabola: false, momentum: 0, onions: 0 });
});
