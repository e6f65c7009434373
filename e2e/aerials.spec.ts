// Aerial skiing in the page: choose the aerials site, see the skier and the 14 buttons of Table 2,
// play a preset jump from the gallery and see the aerials judge's verdict, the same state hash as
// the CLI's; and author a jump with the palette.
import { expect, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { info, openApp, waitForHash } from './helpers';

const index = JSON.parse(readFileSync('public/models/index.json', 'utf8')) as { motions: { file: string; scene: string; code?: string }[] };
const preset = index.motions.find((m) => m.scene === 'aerials-site')!;

test('choosing the aerials site shows the skier on its skis and the 14 buttons of Table 2', async ({ page }) => {
  await openApp(page);
  await page.locator('#scene-select').selectOption('aerials-site');
  await expect(page.locator('#scene-name')).toHaveText('Aerials site');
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

test('a preset jump from the gallery plays to the CLI\'s hash and shows the aerials verdict', async ({ page }) => {
  test.setTimeout(180_000);
  const cli = JSON.parse(execFileSync(process.execPath, ['bin/airtime.mjs', 'sim', `public/models/${preset.file}`], { encoding: 'utf8' }).trim());
  await openApp(page);
  await page.keyboard.press('g');
  const item = page.locator(`.gallery-item[data-code="${preset.code}"]`);
  await expect(item).toContainText(cli.judge.name);
  await item.click();
  // The verdict comes with the new take (the empty dive take's hash is on screen until then).
  const verdict = page.locator('#judge-verdict');
  await expect(verdict).toHaveAttribute('data-code', preset.code!, { timeout: 60_000 });
  expect(await waitForHash(page)).toBe(cli.stateHash);
  await expect(verdict).toContainText(cli.judge.landing);
  await expect(verdict).toContainText('s in the air');
});
