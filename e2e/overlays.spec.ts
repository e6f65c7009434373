// The physics overlays (issue 12, item 1) on the real page: off by default and drawing nothing; on,
// mid-flight, the centre of mass's path so far, the flight's parabola, the angular momentum (about
// the somersault axis, its size the flight's), and four onion skins; off again, gone. Then the
// overlays from the core's probe (the take simulated again on a pool worker): contacts and the
// balance target on the platform, none in the air, and the plot panel's series under the timeline.
import { expect, test } from '@playwright/test';
import { info, playPreset } from './helpers';

const overlays = (page: import('@playwright/test').Page) => page.evaluate(() => window.__airtime!.overlays!);

test('overlays: centre-of-mass path, parabola, angular momentum and onion skins, each a toggle; then contacts and balance on the platform and none in flight, and the plot', async ({ page }) => {
  test.setTimeout(180_000);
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

  // The probe's overlays and the plot (on the same take: one page, one dive played).
  expect(await overlays(page)).toMatchObject({ contacts: 0, balance: false, probed: false });
  for (const k of ['contacts', 'balance', 'plot']) await page.locator(`#overlay-bar [data-overlay="${k}"]`).click();
  await expect(page.locator('#plot-panel')).toBeVisible();
  // The probe run comes back from the pool: the track is the take's.
  await expect.poll(async () => (await overlays(page)).probed, { timeout: 30_000 }).toBe(true);
  await page.locator('#viewport').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Home');
  await page.keyboard.press('Shift+ArrowRight'); // 0.16 s: standing on the platform
  await expect.poll(async () => (await overlays(page)).contacts).toBeGreaterThan(0);
  expect((await overlays(page)).balance).toBe(true);
  for (let i = 0; i < 13; i++) await page.keyboard.press('Shift+ArrowRight'); // 2.24 s: in the air
  await expect.poll(async () => (await overlays(page)).contacts).toBe(0);
  expect((await overlays(page)).balance).toBe(false);
  // The plot: somersault and twist by default, drawn over the take; the playhead at the time shown.
  const plot = page.locator('#plot svg');
  await expect(plot).toHaveAttribute('data-series', 'turns');
  expect(Number(await plot.getAttribute('data-points'))).toBeGreaterThan(100);
  // 101B turns about half a somersault before the water: the plot's top is near 180°.
  expect(Number(await plot.getAttribute('data-max'))).toBeGreaterThan(150);
  // A press on the plot scrubs the playhead there, as on the timeline (the plot keeps its times).
  const box = (await plot.boundingBox())!;
  await page.mouse.click(box.x + 14 + 0.5 * (box.width - 28), box.y + box.height / 2);
  await expect.poll(async () => Math.abs((await info(page)).time - 2.5), { timeout: 20_000 }).toBeLessThan(0.05);
  // A joint against its PD target.
  await page.locator('#plot-series').selectOption('dof:0');
  await expect(plot).toHaveAttribute('data-series', 'dof:0');
  await expect(plot.locator('polyline[data-label="target"]').first()).toBeAttached();
  // The cost through time: diving's entry cost builds up from the water.
  await page.locator('#plot-series').selectOption('cost');
  expect(Number(await plot.getAttribute('data-points'))).toBeGreaterThan(10);
  // Off: nothing drawn, the panel gone.
  for (const k of ['contacts', 'balance', 'plot']) await page.locator(`#overlay-bar [data-overlay="${k}"]`).click();
  await expect(page.locator('#plot-panel')).toBeHidden();
  await expect.poll(async () => (await overlays(page)).contacts).toBe(0);
});
