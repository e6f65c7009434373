// "All events" in the optimizer panel (issue 12, item 2's multi-parameter optimization): every
// event after t = 0, times and x, y together, by the simplex method on a pool worker; the take's
// cost goes down in one undoable edit, with the ghost.
import { expect, test } from '@playwright/test';
import { nextTake, playPreset, takeHash } from './helpers';

test('All events: the simplex method lowers 101B\'s entry cost in one undoable edit', async ({ page }) => {
  test.setTimeout(180_000);
  await playPreset(page);
  const before = await takeHash(page);
  const undoDepth = () => page.evaluate(() => window.__airtime!.undoDepth);
  const undo = await undoDepth();
  await page.locator('#btn-optimize-all').click();
  const result = page.locator('#opt-result');
  await expect(result).toContainText('Moved 4 events together', { timeout: 150_000 });
  const [, from, to] = /cost (\d+\.\d+) → (\d+\.\d+)/.exec((await result.textContent())!)!;
  expect(Number(to)).toBeLessThan(Number(from));
  await nextTake(page, before);
  expect(await undoDepth()).toBe(undo + 1);
  expect(await page.evaluate(() => window.__airtime!.ghostSteps)).toBeGreaterThan(0);
});
