// "Find me a …" in the page (issue 12, item 2): a dive no preset holds is searched for on the worker
// pool, shown as it goes, and loaded as a normal take that the judge names; a search can be cancelled
// and leaves the take as it was; on the half-pipe, a hit no pipe preset holds is found the same way.
import { expect, test } from '@playwright/test';
import { info, openApp } from './helpers';

test('find 105C: the search finds it, the take loads and plays, and the judge calls it 105C', async ({ page }) => {
  test.setTimeout(180_000);
  await openApp(page);
  const index = await (await page.request.get('/models/index.json')).json() as { motions: { code?: string }[] };
  expect(index.motions.map((m) => m.code)).not.toContain('105C');
  await page.locator('#find-code').fill('105C');
  await page.locator('#btn-find').click();
  await expect(page.locator('#find-result')).toContainText('Found 105C', { timeout: 120_000 });
  await expect.poll(() => page.evaluate(() => window.__airtime!.verdictCode), { timeout: 60_000 }).toBe('105C');
  expect((await info(page)).events.length).toBeGreaterThan(3);
});

test('a search can be cancelled; a code the judge cannot name is refused', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  await page.locator('#find-code').fill('XYZ');
  await page.locator('#btn-find').click();
  await expect(page.locator('#find-result')).toContainText('not a code');
  await page.locator('#find-code').fill('109C'); // 4½ somersaults from 5 m: not found in a minute
  await page.locator('#btn-find').click();
  await expect(page.locator('#find-progress-row')).toBeVisible();
  await expect(page.locator('#find-result')).toContainText('Best so far', { timeout: 30_000 });
  await page.locator('#btn-find-cancel').click();
  await expect(page.locator('#find-result')).toContainText('cancelled');
  await expect(page.locator('#find-progress-row')).toBeHidden();
  expect((await info(page)).events).toEqual([]);
});

test('find bs0 on the 18 ft pipe: a straight air no pipe preset holds, found from the presets and ridden away', async ({ page }) => {
  test.setTimeout(180_000);
  await openApp(page);
  await page.locator('#scene-select').selectOption('halfpipe-18ft');
  await expect(page.locator('.pbutton')).toHaveCount(6);
  await page.locator('#find-code').fill('bs0');
  await page.locator('#btn-find').click();
  await expect(page.locator('#find-result')).toContainText('Found bs0', { timeout: 120_000 });
  await expect(page.locator('#find-result')).toContainText('riding away');
  await expect.poll(() => page.evaluate(() => window.__airtime!.verdictCode), { timeout: 60_000 }).toBe('bs0');
  const actions = (await info(page)).events.map((e) => e.action);
  expect(actions).toContain('takeoff');
  expect(actions.filter((a) => a.startsWith('grab'))).toEqual([]);
});
