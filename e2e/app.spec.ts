// The page, in Chromium, on the production build: the real worker and the real wasm simulation.
import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { choosePreset, cliSim, HASH_RE, info, openApp, PRESET, waitForHash } from './helpers';

/** Mean RGB of a (2r+1)^2 patch of a PNG, decoded in the page (no decoder needed in Node). */
async function samplePatches(page: Page, png: Buffer, points: { x: number; y: number }[], r = 3): Promise<number[][]> {
  const url = 'data:image/png;base64,' + png.toString('base64');
  return page.evaluate(
    async ({ url, points, r }) => {
      const img = new Image();
      img.src = url;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d')!;
      g.drawImage(img, 0, 0);
      return points.map(({ x, y }) => {
        const d = g.getImageData(Math.round(x) - r, Math.round(y) - r, 2 * r + 1, 2 * r + 1).data;
        const sum = [0, 0, 0];
        for (let i = 0; i < d.length; i += 4) for (let k = 0; k < 3; k++) sum[k] += d[i + k];
        const n = d.length / 4;
        return sum.map((s) => s / n);
      });
    },
    { url, points, r },
  );
}

const reddish = ([r, g, b]: number[]) => r > g + 40 && r > b + 40;

test('(a) the app loads, the worker is ready and the canvas shows the 13-segment diver', async ({ page }) => {
  await openApp(page);
  const i = await info(page);
  expect(i.ready).toBe(true);
  expect(i.time).toBe(0);
  expect(i.segmentCount).toBe(13);
  const names = await page.evaluate(() => window.__airtime!.segmentNames());
  expect(names).toHaveLength(13);
  expect(names).toContain('torso');
  await expect(page.locator('canvas.view-canvas')).toBeVisible();
  await expect(page.locator('#view-message')).toBeHidden();
  // An empty take has no result: no hash, and the verdict box says what to do.
  await expect(page.locator('#state-hash')).toHaveText('');
  await expect(page.locator('#judge-verdict')).toContainText('empty take');

  // Where the diver's torso appears on screen, and two points well beside it.
  const torso = await page.evaluate(() => window.__airtime!.project('torso'));
  expect(torso?.visible).toBe(true);
  const box = (await page.locator('#viewport').boundingBox())!;
  expect(torso!.x).toBeGreaterThan(box.x);
  expect(torso!.x).toBeLessThan(box.x + box.width);
  const png = await page.screenshot();
  const [onDiver, left, right] = await samplePatches(page, png, [
    { x: torso!.x, y: torso!.y },
    { x: torso!.x - 140, y: torso!.y },
    { x: torso!.x + 140, y: torso!.y },
  ]);
  // The swimsuit is red; the sky, the water and the platform beside the diver are not.
  expect(reddish(onDiver), `torso pixels ${onDiver.map(Math.round)}`).toBe(true);
  expect(reddish(left), `left of the diver ${left.map(Math.round)}`).toBe(false);
  expect(reddish(right), `right of the diver ${right.map(Math.round)}`).toBe(false);
  const diff = onDiver.reduce((s, v, k) => s + Math.abs(v - left[k]), 0);
  expect(diff).toBeGreaterThan(60);
});

test('(b) a press inside a palette button records (x, y) from its bottom-left corner on the timeline', async ({ page }) => {
  await openApp(page);
  await expect(page.locator('.pbutton')).toHaveCount(12);
  const face = page.locator('.pbutton[data-action="crouch-forward"] .pbutton-face');
  const box = (await face.boundingBox())!;
  // 25 % from the left, 75 % from the bottom (= 25 % from the top).
  await page.mouse.click(box.x + 0.25 * box.width, box.y + 0.25 * box.height);
  const marker = page.locator('.marker[data-action="crouch-forward"]');
  await expect(marker).toHaveCount(1);
  const x = Number(await marker.getAttribute('data-x'));
  const y = Number(await marker.getAttribute('data-y'));
  const t = Number(await marker.getAttribute('data-t'));
  expect(Math.abs(x - 0.25)).toBeLessThan(0.02);
  expect(Math.abs(y - 0.75)).toBeLessThan(0.02);
  expect(t).toBe(0); // paused at t = 0
  // The red cross-hairs mark the same point in the same button.
  const cross = page.locator('.pbutton[data-action="crouch-forward"] .crosshair');
  await expect(cross).toHaveCount(1);
  expect(Math.abs(Number(await cross.getAttribute('data-x')) - 0.25)).toBeLessThan(0.02);
  const dot = (await cross.locator('.crosshair-dot').boundingBox())!;
  expect(Math.abs(dot.x + dot.width / 2 - (box.x + 0.25 * box.width))).toBeLessThan(3);
  expect(Math.abs(dot.y + dot.height / 2 - (box.y + 0.25 * box.height))).toBeLessThan(3);
  expect((await info(page)).events).toEqual([{ t: 0, action: 'crouch-forward', x, y }]);

  // A second press elsewhere moves the cross-hairs; clicking the first marker brings them back.
  const pike = (await page.locator('.pbutton[data-action="pike"] .pbutton-face').boundingBox())!;
  await page.mouse.click(pike.x + 0.9 * pike.width, pike.y + 0.9 * pike.height);
  await expect(page.locator('.marker')).toHaveCount(2);
  await expect(page.locator('.pbutton[data-action="pike"] .crosshair')).toHaveCount(1);
  await marker.click();
  await expect(page.locator('.pbutton[data-action="crouch-forward"] .crosshair')).toHaveCount(1);
  await expect(page.locator('#event-detail')).toContainText('crouch forward');

  // Shift+press in the selected event's button adjusts that event instead of adding one.
  await page.keyboard.down('Shift');
  await page.mouse.click(box.x + 0.6 * box.width, box.y + 0.6 * box.height);
  await page.keyboard.up('Shift');
  await expect(page.locator('.marker')).toHaveCount(2);
  await expect.poll(async () => Number(await marker.getAttribute('data-x'))).toBeCloseTo(0.6, 1);
  expect(Math.abs(Number(await marker.getAttribute('data-y')) - 0.4)).toBeLessThan(0.02);
  expect(Math.abs(Number(await page.locator('.pbutton[data-action="crouch-forward"] .crosshair').getAttribute('data-x')) - 0.6)).toBeLessThan(0.02);
});

test('(c) playing the preset takes the diver into the water and shows the entry cost', async ({ page }) => {
  test.setTimeout(150_000);
  await openApp(page);
  await choosePreset(page);
  await expect(page.locator('.marker')).toHaveCount(JSON.parse(readFileSync(PRESET, 'utf8')).events.length);
  await expect.poll(async () => (await info(page)).playing, { timeout: 20_000 }).toBe(true);
  const hash = await waitForHash(page);
  expect(hash).toMatch(HASH_RE);
  await expect(page.locator('#btn-play')).toContainText('Replay');
  // The diver went in: the cost window opened (and closed) and its value is shown.
  await expect(page.locator('#entry-cost')).toHaveText(/^\d+\.\d{3} rad·s$/);
  await expect(page.locator('#entry-detail')).toContainText('mean');
  await expect(page.locator('#entry-detail')).toContainText('at touch');
  const metrics = await page.evaluate(() => window.__airtime!.metrics);
  expect(metrics?.firstTouch).toBeGreaterThan(0);
  expect(metrics?.submerged).toBeGreaterThan(metrics!.firstTouch!);
  // The follow camera kept the diver in view all the way in.
  expect((await page.evaluate(() => window.__airtime!.project('pelvis')))?.visible).toBe(true);
});

test('(d) the final state hash equals the CLI\'s, and reset replays the take to the same hash', async ({ page }) => {
  test.setTimeout(240_000);
  await openApp(page);
  await choosePreset(page);
  const hash = await waitForHash(page);
  const cli = cliSim(PRESET);
  expect(hash).toBe(cli.stateHash);

  // Playback reaches the end of the take with that very state.
  await expect.poll(async () => (await info(page)).finishedHash, { timeout: 60_000 }).toBe(cli.stateHash);

  // R: playhead back to t = 0 with the events (and the take) kept; Space replays them to the end.
  await page.keyboard.press('r');
  await expect.poll(async () => (await info(page)).time).toBe(0);
  expect((await info(page)).finishedHash).toBeNull();
  expect((await info(page)).events.length).toBeGreaterThan(0);
  await expect(page.locator('#state-hash')).toHaveText(cli.stateHash);
  await page.keyboard.press('Space');
  await expect.poll(async () => (await info(page)).finishedHash, { timeout: 60_000 }).toBe(cli.stateHash);
});

test('keyboard: speed keys select slow motion, Space plays and pauses, palette presses land at the current time', async ({ page }) => {
  await openApp(page);
  await page.keyboard.press('4');
  await expect(page.locator('#speed')).toHaveValue('0.1');
  await page.keyboard.press('3');
  await expect(page.locator('#speed')).toHaveValue('0.25');
  const t0 = Date.now();
  await page.keyboard.press('Space');
  await expect.poll(async () => (await info(page)).time, { timeout: 20_000 }).toBeGreaterThan(0.05);
  await page.waitForTimeout(1000);
  await page.keyboard.press('Space');
  const wall = (Date.now() - t0) / 1000;
  const paused = await info(page);
  expect(paused.playing).toBe(false);
  // Slow motion: never faster than a quarter of the wall clock.
  expect(paused.time).toBeLessThanOrEqual(0.25 * wall + 0.02);
  await page.waitForTimeout(500);
  expect((await info(page)).time).toBe(paused.time); // paused means paused

  const face = (await page.locator('.pbutton[data-action="stand-forward"] .pbutton-face').boundingBox())!;
  await page.mouse.click(face.x + face.width / 2, face.y + face.height / 2);
  const marker = page.locator('.marker[data-action="stand-forward"]');
  await expect(marker).toHaveCount(1);
  expect(Number(await marker.getAttribute('data-t'))).toBeCloseTo(paused.time, 6);
  await page.keyboard.press('2');
  await expect(page.locator('#speed')).toHaveValue('0.5');
  await page.keyboard.press('1');
  await expect(page.locator('#speed')).toHaveValue('1');

  // Clear events: the take is empty and the run is back at t = 0.
  await page.locator('#btn-clear').click();
  await expect(page.locator('.marker')).toHaveCount(0);
  await expect.poll(async () => (await info(page)).time).toBe(0);
});

test('a broken motion file is reported by file and field, and the take on screen is kept', async ({ page }) => {
  await page.route('**/models/motions/dive-101b.json', async (route) => {
    const motion = JSON.parse(readFileSync(PRESET, 'utf8'));
    motion.events[1].action = 'cannonball';
    await route.fulfill({ contentType: 'application/json', body: JSON.stringify(motion) });
  });
  await openApp(page);
  const face = (await page.locator('.pbutton[data-action="pike"] .pbutton-face').boundingBox())!;
  await page.mouse.click(face.x + face.width / 2, face.y + face.height / 2);
  await expect(page.locator('.marker')).toHaveCount(1);
  await choosePreset(page);
  const banner = page.locator('#error-banner');
  await expect(banner).toBeVisible();
  await expect(banner).toContainText('dive-101b.json');
  await expect(banner).toContainText('events[1].action');
  await expect(banner).toContainText('cannonball');
  // Nothing the user made is lost: the earlier event is still there and the app still runs.
  await expect(page.locator('.marker[data-action="pike"]')).toHaveCount(1);
  await expect(page.locator('#btn-play')).toBeEnabled();
  await page.locator('#error-dismiss').click();
  await expect(banner).toBeHidden();
});

test('a simulation that blows up stops with a clear message; the take survives and reset recovers', async ({ page }) => {
  test.setTimeout(120_000);
  // A scene whose speed limit the fall from the platform must exceed: the core declares it blown up.
  await page.route('**/models/scenes/platform-5m.json', async (route) => {
    const scene = JSON.parse(readFileSync('public/models/scenes/platform-5m.json', 'utf8'));
    scene.physics.maxSpeed = 1.5;
    await route.fulfill({ contentType: 'application/json', body: JSON.stringify(scene) });
  });
  await openApp(page);
  await choosePreset(page);
  const banner = page.locator('#error-banner');
  await expect(banner).toBeVisible({ timeout: 60_000 });
  await expect(banner).toContainText('blew up');
  await expect(banner).toContainText('events are kept');
  const stoppedAt = (await info(page)).time;
  expect(stoppedAt).toBeGreaterThan(0);
  expect((await info(page)).playing).toBe(false);
  await expect(page.locator('.marker')).toHaveCount(JSON.parse(readFileSync(PRESET, 'utf8')).events.length);
  await page.keyboard.press('r');
  await expect.poll(async () => (await info(page)).time).toBe(0);
  await expect(banner).toBeHidden();
  await expect(page.locator('.marker')).toHaveCount(JSON.parse(readFileSync(PRESET, 'utf8')).events.length);
});

test('without WebGL the page says so and the simulation, palette and timeline still work', async ({ page }) => {
  await page.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      if (/webgl/i.test(type)) return null;
      return (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof original;
  });
  await page.goto('/');
  await page.waitForFunction(() => window.__airtime?.ready === true, null, { timeout: 30_000 });
  await expect(page.locator('#view-message')).toBeVisible();
  await expect(page.locator('#view-message')).toContainText('WebGL');
  expect((await info(page)).segmentCount).toBe(0);
  const face = (await page.locator('.pbutton[data-action="tuck"] .pbutton-face').boundingBox())!;
  await page.mouse.click(face.x + face.width / 2, face.y + face.height / 2);
  await expect(page.locator('.marker[data-action="tuck"]')).toHaveCount(1);
  await page.keyboard.press('Space');
  await expect.poll(async () => (await info(page)).time, { timeout: 20_000 }).toBeGreaterThan(0.2);
});

test('a take authored live, exported as a motion file, replays in the CLI to the page\'s final hash', async ({ page }, testInfo) => {
  test.setTimeout(180_000);
  await openApp(page);
  const pressAt = async (action: string, fx: number, fy: number) => {
    const b = (await page.locator(`.pbutton[data-action="${action}"] .pbutton-face`).boundingBox())!;
    await page.mouse.click(b.x + fx * b.width, b.y + (1 - fy) * b.height);
  };
  await pressAt('stand-forward', 0.55, 0.1);
  await page.keyboard.press('2'); // half speed: presses land mid-run at whatever times they land
  await page.keyboard.press('Space');
  await expect.poll(async () => (await info(page)).time, { timeout: 30_000 }).toBeGreaterThan(0.3);
  await pressAt('crouch-forward', 0.5, 0.5);
  await expect.poll(async () => (await info(page)).time, { timeout: 30_000 }).toBeGreaterThan(0.8);
  await pressAt('takeoff-forward', 0.3, 0.7);
  await expect(page.locator('.marker')).toHaveCount(3);
  const events = (await info(page)).events;
  expect(events[1].t).toBeGreaterThan(0);
  const hash = await waitForHash(page, 150_000);

  const download = page.waitForEvent('download');
  await page.locator('#btn-export').click();
  const file = testInfo.outputPath('take.json');
  await (await download).saveAs(file);
  const saved = JSON.parse(readFileSync(file, 'utf8'));
  expect(saved.events).toEqual(events);
  expect(cliSim(file).stateHash).toBe(hash);
});
