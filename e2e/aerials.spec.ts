// Aerial skiing in the page: choose the aerials site, see the skier and the 14 buttons of Table 2,
// play a preset jump from the gallery and see the aerials judge's verdict, the same state hash as
// the CLI's; and author a jump with the palette.
import { expect, test } from '@playwright/test';
import { readFileSync, writeFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { info, openApp, waitForHash } from './helpers';

const index = JSON.parse(readFileSync('public/models/index.json', 'utf8')) as { motions: { file: string; scene: string; code?: string }[] };
const preset = index.motions.find((m) => m.scene === 'aerials-site')!;
const poolPreset = index.motions.find((m) => m.scene === 'aerials-water-ramp')!;

test('choosing the aerials site shows the skier on its skis and the 14 buttons of Table 2', async ({ page }) => {
  await openApp(page);
  await page.locator('#scene-select').selectOption('aerials-site');
  await expect(page.locator('#scene-name')).toHaveText('Aerials site');
  await expect(page.locator('#entry-cost')).toBeHidden(); // a water sensor's readout: no water here
  await expect(page.locator('.pbutton')).toHaveCount(14);
  await expect(page.locator('.pbutton[data-action="start-big"]')).toBeVisible();
  await expect.poll(async () => (await info(page)).segmentCount, { timeout: 20_000 }).toBe(15);
  // A press in "start big" puts the skier on the in-run; playing takes it down the hill.
  const face = (await page.locator('.pbutton[data-action="start-big"] .pbutton-face').boundingBox())!;
  await page.mouse.click(face.x + 0.9 * face.width, face.y + 0.8 * face.height);
  await expect(page.locator('.marker[data-action="start-big"]')).toHaveCount(1);
  await page.keyboard.press('Space');
  await expect.poll(async () => (await info(page)).time, { timeout: 20_000 }).toBeGreaterThan(1);
  expect((await info(page)).lastError).toBeNull();
});

for (const jump of [preset, poolPreset])
test(`a preset jump from the gallery (${jump.file}) plays to the CLI's hash and shows the aerials verdict`, async ({ page }) => {
  test.setTimeout(180_000);
  const cli = JSON.parse(execFileSync(process.execPath, ['bin/airtime.mjs', 'sim', `public/models/${jump.file}`], { encoding: 'utf8' }).trim());
  await openApp(page);
  await page.keyboard.press('g');
  const item = page.locator(`.gallery-item[data-code="${jump.code}"][data-scene="${jump.scene}"]`);
  await expect(item).toContainText(cli.judge.name);
  await item.click();
  // The verdict comes when the playing take reaches the end of its run, not before.
  const verdict = page.locator('#judge-verdict');
  await expect(verdict).toContainText('verdict shows when the run ends');
  await expect(verdict).toHaveAttribute('data-code', jump.code!, { timeout: 150_000 });
  expect(await waitForHash(page)).toBe(cli.stateHash);
  await expect(verdict).toContainText(cli.judge.landing);
  await expect(verdict).toContainText('s in the air');
});

test('a jump authored with the palette: presses at scrubbed times, judged, and the CLI replays its file to the page\'s hash', async ({ page }) => {
  test.setTimeout(240_000);
  await openApp(page);
  await page.locator('#scene-select').selectOption('aerials-site');
  await expect(page.locator('.pbutton')).toHaveCount(14);
  const press = async (action: string, x: number, y: number) => {
    const face = (await page.locator(`.pbutton[data-action="${action}"] .pbutton-face`).boundingBox())!;
    await page.mouse.click(face.x + x * face.width, face.y + (1 - y) * face.height);
  };
  const takeHash = () => page.evaluate(() => window.__airtime!.takeHash);
  await press('start-big', 0.97, 0.25);
  await expect.poll(takeHash, { timeout: 60_000 }).not.toBeNull();
  // The back layout's presses (motions/aerial-bL.json), each at the playhead scrubbed to its time.
  const presses: [number, string, number, number][] = [
    [6.56, 'crouch-backward', 0.31, 0.37], [6.85, 'takeoff-backward', 0.21, 0.58], [7.55, 'layout', 0.44, 0.87],
    [9.43, 'landing', 0.98, 0.02], [10.64, 'finish', 0.02, 0.78],
  ];
  const svg = (await page.locator('.timeline-svg').boundingBox())!;
  for (const [t, action, x, y] of presses) {
    const before = await takeHash();
    await page.mouse.click(svg.x + 14 + (t / 12) * (svg.width - 28), svg.y + 90);
    await expect.poll(async () => Math.abs((await info(page)).time - t), { timeout: 20_000 }).toBeLessThan(0.05);
    await press(action, x, y);
    await expect(page.locator(`.marker[data-action="${action}"]`)).toHaveCount(1);
    await expect.poll(async () => { const h = await takeHash(); return h !== null && h !== before; }, { timeout: 60_000 }).toBe(true);
  }
  const events = (await info(page)).events;
  expect(events.map((e) => e.action)).toEqual(['start-big', ...presses.map((p) => p[1])]);
  // The aerials judge has spoken on the take, shown at the end of the run (End).
  await expect(page.locator('#judge-verdict')).toContainText('verdict shows when the run ends');
  await page.keyboard.press('End');
  await expect(page.locator('#judge-verdict')).toContainText('s in the air', { timeout: 30_000 });
  // The same presses as a motion file replay in the CLI to the page's state.
  const file = test.info().outputPath('authored-jump.json');
  writeFileSync(file, JSON.stringify({ format: 'airtime-motion', version: 1, scene: 'aerials-site', name: 'authored', events }));
  const cli = JSON.parse(execFileSync(process.execPath, ['bin/airtime.mjs', 'sim', file], { encoding: 'utf8' }).trim());
  expect(await takeHash()).toBe(cli.stateHash);
});
