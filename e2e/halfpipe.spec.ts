// Half-pipe snowboarding in the page: choose the 18 ft pipe, see the snowboarder on its board, the
// pipe's lips and the 6 buttons of Table 3; author a run with the palette and see the page's take
// match the CLI's replay of the same events, its edge track in the snow, and the judge's note; play
// a stunt preset from the gallery and see it named (spin, grab, amplitude, landing).
import { expect, test } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { cliSim, info, openApp, takeHash, waitForHash } from './helpers';

test('choosing the half-pipe shows the rider on a board, the lips and the 6 buttons of Table 3', async ({ page }) => {
  await openApp(page);
  await page.locator('#scene-select').selectOption('halfpipe-18ft');
  await expect(page.locator('#scene-name')).toHaveText('Half-pipe 18 ft');
  await expect(page.locator('#entry-cost')).toBeHidden();
  await expect(page.locator('.pbutton')).toHaveCount(6);
  for (const a of ['crouch-left', 'crouch-right', 'grab-front', 'grab-back', 'takeoff', 'landing'])
    await expect(page.locator(`.pbutton[data-action="${a}"]`)).toBeVisible();
  await expect.poll(async () => (await info(page)).segmentCount, { timeout: 20_000 }).toBe(14);
  const names = await page.evaluate(() => window.__airtime!.sceneObjectNames);
  expect(names.filter((n: string) => n.startsWith('coping:'))).toHaveLength(2);
  expect(await page.evaluate(() => window.__airtime!.segmentNames())).toContain('board');
});

test('a run authored with the palette: the page\'s take is the CLI\'s, and the judge says there was no hit', async ({ page }) => {
  test.setTimeout(180_000);
  await openApp(page);
  await page.locator('#scene-select').selectOption('halfpipe-18ft');
  await expect(page.locator('.pbutton')).toHaveCount(6);
  const face = (await page.locator('.pbutton[data-action="crouch-left"] .pbutton-face').boundingBox())!;
  await page.mouse.click(face.x + 0.5 * face.width, face.y + 0.5 * face.height);
  await expect.poll(() => takeHash(page), { timeout: 90_000 }).not.toBeNull();
  const { events } = await info(page);
  expect(events.map((e) => e.action)).toEqual(['crouch-left']);
  const dir = mkdtempSync(join(tmpdir(), 'airtime-hp-'));
  const file = join(dir, 'ride.json');
  writeFileSync(file, JSON.stringify({ format: 'airtime-motion', version: 1, scene: 'halfpipe-18ft', name: 'ride', events }));
  expect(await takeHash(page)).toBe(cliSim(file).stateHash);
  // The board's edge leaves its track in the snow: a 14 s ride on the snow, a segment every 10 ms,
  // drawn as far as the playhead has come (none at the start, all of it at the end).
  await expect.poll(() => page.evaluate(() => window.__airtime!.trackSegments)).toBeGreaterThan(1000);
  const total = await page.evaluate(() => window.__airtime!.trackSegments);
  const svg = (await page.locator('.timeline-svg').boundingBox())!;
  const scrub = async (t: number) => {
    await page.mouse.click(svg.x + 14 + (t / 14) * (svg.width - 28), svg.y + 90);
    await expect.poll(async () => Math.abs((await info(page)).time - t), { timeout: 20_000 }).toBeLessThan(0.05);
  };
  const shown = () => page.evaluate(() => window.__airtime!.trackSegmentsShown);
  // One second in: under 100 segments of 10 ms (the board lands on the deck from 5 cm first).
  await scrub(1);
  await expect.poll(shown).toBeGreaterThan(75);
  expect(await shown()).toBeLessThan(106);
  await scrub(14);
  await expect.poll(shown).toBe(total);
  // Riding straight down the middle never leaves the snow off a wall: the judge's note says so.
  await expect(page.locator('#judge-verdict')).toContainText('no hit');
  // The edge overlay: the board's edge angle at the playhead, from the take's probe run.
  await page.locator('#overlay-bar [data-overlay="edge"]').click();
  await expect.poll(() => page.evaluate(() => window.__airtime!.overlays!.probed), { timeout: 30_000 }).toBe(true);
  await scrub(6);
  await expect(page.locator('#overlay-readout')).toHaveText(/^edge -?\d+°$/);
  expect((await info(page)).lastError).toBeNull();
});

test('the back grab preset from the gallery plays to the CLI\'s hash, named a backside melon and ridden away', async ({ page }) => {
  test.setTimeout(180_000);
  const file = 'public/models/motions/halfpipe-back-grab.json';
  const cli = JSON.parse(execFileSync(process.execPath, ['bin/airtime.mjs', 'sim', file], { encoding: 'utf8' }).trim());
  expect(cli.judge.code).toBe('bs0-melon');
  await openApp(page);
  await page.keyboard.press('g');
  const item = page.locator('.gallery-item[data-code="bs0-melon"]');
  await expect(item).toContainText('backside melon');
  await item.click();
  const verdict = page.locator('#judge-verdict');
  await expect(verdict).toHaveAttribute('data-code', 'bs0-melon', { timeout: 150_000 });
  expect(await waitForHash(page)).toBe(cli.stateHash);
  await expect(verdict).toContainText('melon: front hand on the heel');
  await expect(verdict).toContainText('above the coping');
  await expect(verdict).toContainText('riding away');
});
