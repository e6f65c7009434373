// Camera presets (issue 11, item 5): the camera bar and the V and F keys. Default is the scene's own
// camera (the side view for a dive); Front comes round a quarter turn; Top looks down from above;
// with Follow off the camera stays put while the diver moves; Reset puts it back at its view's place.
import { expect, test, type Page } from '@playwright/test';
import { choosePreset, info, openApp } from './helpers';

type Cam = { view: string; following: boolean; position: [number, number, number] };
const camera = (page: Page) => page.evaluate(() => window.__airtime!.camera as Cam);
const pelvis = (page: Page) => page.evaluate(() => window.__airtime!.bodyPosition('pelvis')!);
/** The camera's place relative to the pelvis, after the view has settled. */
async function offset(page: Page): Promise<number[]> {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const c = (await camera(page)).position, p = await pelvis(page);
  return [c[0] - p[0], c[1] - p[1], c[2] - p[2]];
}

test('camera presets: default (side), front, top, follow off and reset, from the bar and the keys', async ({ page }) => {
  await openApp(page);
  const side = await offset(page);
  expect((await camera(page)).view).toBe('default');
  const d = Math.hypot(...side);
  await page.locator('#camera-bar [data-view="front"]').click();
  await expect(page.locator('#camera-bar [data-view="front"]')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('#camera-bar [data-view="default"]')).toHaveAttribute('aria-pressed', 'false');
  const front = await offset(page);
  expect((await camera(page)).view).toBe('front');
  // A quarter turn about world up: the same distance and height, the horizontal part at right angles.
  expect(Math.hypot(...front)).toBeCloseTo(d, 1);
  expect(front[1]).toBeCloseTo(side[1], 1);
  expect(Math.abs(front[0] * side[0] + front[2] * side[2])).toBeLessThan(0.05 * d * d);
  // V: the next view, top: well above the diver.
  await page.locator('#viewport').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('v');
  expect((await camera(page)).view).toBe('top');
  const top = await offset(page);
  expect(top[1]).toBeGreaterThan(0.8 * d);
  // F: the camera stays while the dive plays; Follow on again follows.
  await page.keyboard.press('f');
  await expect(page.locator('#cam-follow')).toHaveAttribute('aria-pressed', 'false');
  const still = (await camera(page)).position;
  await choosePreset(page);
  await expect.poll(async () => (await info(page)).time, { timeout: 30_000 }).toBeGreaterThan(1);
  expect((await camera(page)).position).toEqual(still);
  await page.locator('#cam-follow').click();
  await page.locator('#cam-reset').click();
  await page.keyboard.press('k');
  const back = await offset(page);
  for (let i = 0; i < 3; i++) expect(back[i]).toBeCloseTo(top[i], 1);
  expect(await page.evaluate(() => window.__airtime!.lastError)).toBeNull();
});
