// The character and the water as drawn (issue 11, item 9): a skinned human over the 13 links, a pool
// with walls, floor and decks, and a splash at the simulated entry that plays with the playhead.
import { expect, test } from '@playwright/test';
import { info, playPreset } from './helpers';

test('the diver is one skinned figure over its 13 links, above a pool with walls, a floor and decks', async ({ page }) => {
  await playPreset(page);
  const names: string[] = await page.evaluate(() => window.__airtime!.sceneObjectNames);
  expect(names).toContain('segment:figure');
  expect(names.filter((n) => n.startsWith('segment:') && n !== 'segment:figure')).toHaveLength(13);
  for (const part of ['scenery:wall under the platform', 'scenery:far wall', 'scenery:left wall', 'scenery:right wall', 'scenery:pool floor', 'scenery:deck left', 'water'])
    expect(names).toContain(part);
  expect((await info(page)).segmentCount).toBe(13);
});

test('the splash appears where and when the diver went in, and scrubbing back takes it away', async ({ page }) => {
  test.setTimeout(150_000);
  await playPreset(page);
  const splash = () => page.evaluate(() => window.__airtime!.splash);
  // The splash is placed once the finished take's track is in (it can trail the end of play).
  await expect.poll(async () => (await splash()).time, { timeout: 30_000 }).not.toBeNull();
  const entry = (await splash()).time!;
  // 101B goes in about 2.7 s into the take.
  expect(entry).toBeGreaterThan(2);
  expect(entry).toBeLessThan(3.5);
  await page.locator('body').press('Home');
  await expect.poll(async () => (await info(page)).time).toBe(0);
  // The playhead moves when the seek's frame arrives; the splash goes at the next drawn frame.
  await expect.poll(async () => (await splash()).shown).toBe(false);
  // Ten frames at a time (1/6 s) to a quarter of a second after the entry.
  const steps = Math.ceil((entry + 0.25) * 6);
  for (let i = 0; i < steps; i++) await page.keyboard.press('Shift+ArrowRight');
  await expect.poll(async () => (await info(page)).time, { timeout: 10_000 }).toBeGreaterThan(entry);
  await expect.poll(async () => (await splash()).shown).toBe(true);
  expect((await splash()).drops).toBeGreaterThan(0);
  await page.keyboard.press('Home');
  await expect.poll(async () => (await splash()).shown).toBe(false);
});
