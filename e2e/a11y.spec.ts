// axe-core (issue 11, item 10) on the main views: the empty take, a playing take, the gallery, the
// optimizer with its curve, the help, a gamepad ride, and the phone layout. No violations.
import AxeBuilder from '@axe-core/playwright';
import { expect, test, type Page } from '@playwright/test';
import { choosePreset, openApp } from './helpers';

async function violations(page: Page): Promise<string[]> {
  const r = await new AxeBuilder({ page }).analyze();
  return r.violations.map((v) => `${v.id} (${v.impact}): ${v.help} at ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(', ')}`);
}

test('axe finds no violations on the empty take, a playing take, the gallery, the optimizer, the help and a ride', async ({ page }) => {
  test.setTimeout(180_000);
  await openApp(page);
  expect(await violations(page), 'empty take').toEqual([]);
  await choosePreset(page);
  await expect.poll(() => page.evaluate(() => window.__airtime!.playing)).toBe(true);
  expect(await violations(page), 'playing take').toEqual([]);
  await page.locator('#btn-gallery').click();
  await expect(page.locator('#gallery')).toBeVisible();
  expect(await violations(page), 'gallery').toEqual([]);
  await page.keyboard.press('Escape');
  await expect.poll(() => page.evaluate(() => window.__airtime!.playing), { timeout: 60_000 }).toBe(false);
  await page.locator('.marker').nth(4).click();
  await page.locator('#opt-samples').fill('5');
  await page.locator('#btn-optimize').click();
  await expect(page.locator('.curve-point')).toHaveCount(5, { timeout: 60_000 });
  expect(await violations(page), 'optimizer').toEqual([]);
  // Every overlay on, the plot panel open with its series.
  for (const b of await page.locator('#overlay-bar [data-overlay]').all()) await b.click();
  await expect(page.locator('#plot svg')).toHaveAttribute('data-points', /^[1-9]/, { timeout: 30_000 });
  expect(await violations(page), 'overlays and plot').toEqual([]);
  await page.locator('#btn-help').click();
  expect(await violations(page), 'help').toEqual([]);
  await page.keyboard.press('Escape');
  await page.locator('#scene-select').selectOption('ride-flags');
  await expect(page.locator('#scene-name')).toHaveText('Ride: flags');
  await page.waitForFunction(() => window.__airtime!.ready);
  expect(await violations(page), 'ride').toEqual([]);
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  test('axe finds no violations in the phone layout', async ({ page }) => {
    await openApp(page);
    expect(await violations(page)).toEqual([]);
  });
});
