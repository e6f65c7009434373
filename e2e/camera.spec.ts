// Camera presets (issue 11, item 5): the camera bar and the V and F keys. Default is the scene's own
// camera (for a dive: from the side, holding the whole arc from the platform to the water); Side is
// the scene's offset from the diver; Front comes round a quarter turn; Top looks down from above;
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

test('camera presets: side, front, top, follow off and reset, from the bar and the keys', async ({ page }) => {
  await openApp(page);
  expect((await camera(page)).view).toBe('default');
  await page.locator('#camera-bar [data-view="side"]').click();
  const side = await offset(page);
  const d = Math.hypot(...side);
  await page.locator('#camera-bar [data-view="front"]').click();
  await expect(page.locator('#camera-bar [data-view="front"]')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('#camera-bar [data-view="side"]')).toHaveAttribute('aria-pressed', 'false');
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

test('the default view holds the whole dive: the camera barely moves while the diver crosses the frame', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  expect((await camera(page)).view).toBe('default');
  await choosePreset(page);
  const seen: { cam: number[]; visible: boolean; y: number }[] = [];
  const sample = async () => {
    const c = (await camera(page)).position;
    const p = await page.evaluate(() => window.__airtime!.project('pelvis'));
    seen.push({ cam: c, visible: p?.visible ?? false, y: (await pelvis(page))[1] });
  };
  await expect.poll(async () => {
    await sample();
    return (await info(page)).playing === false && (await info(page)).time > 2;
  }, { timeout: 60_000, intervals: [150] }).toBe(true);
  // The run's end stops play as its last frame arrives; the view draws its way to that frame over
  // the next few frames (a slow renderer lags), so the sampling goes on until the drawn diver is in.
  await expect.poll(async () => {
    await sample();
    return seen[seen.length - 1].y;
  }, { timeout: 10_000, intervals: [150] }).toBeLessThan(0);
  // The diver went from the platform (5 m up) into the water, in view all the way...
  expect(Math.max(...seen.map((s) => s.y))).toBeGreaterThan(4.5);
  expect(seen.filter((s) => !s.visible)).toEqual([]);
  // ...while the camera moved a quarter of the way with it, not the whole 5 m (the scene does not swing).
  const ys = seen.map((s) => s.cam[1]);
  const fall = Math.max(...seen.map((s) => s.y)) - Math.min(...seen.map((s) => s.y));
  expect(Math.max(...ys) - Math.min(...ys)).toBeLessThan(0.4 * fall);
});
