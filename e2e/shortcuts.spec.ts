// The key table on the real page: the legend is written from it, Space in a text field types
// instead of playing, and Space after clicking a button still plays and pauses.
import { expect, test } from '@playwright/test';
import { info, openApp } from './helpers';

test('the legend lists the shortcuts; a text field keeps Space, a clicked button does not', async ({ page }) => {
  await openApp(page);
  const legend = page.locator('.panel-section.keys');
  await expect(legend).toContainText('Space play / pause');
  await expect(legend).toContainText('Ctrl+Z undo · Ctrl+Shift+Z / Ctrl+Y redo');
  await expect(legend.locator('kbd', { hasText: 'Esc' })).toHaveCount(1);

  const samples = page.locator('#opt-samples');
  await samples.focus();
  await page.keyboard.press('Space');
  await page.waitForTimeout(300);
  expect((await info(page)).playing).toBe(false);

  await page.locator('#btn-play').click(); // plays; the button keeps the focus
  await expect.poll(async () => (await info(page)).playing).toBe(true);
  await page.keyboard.press('Space'); // pauses once (not paused by the key, then played by the button)
  await page.waitForTimeout(300);
  expect((await info(page)).playing).toBe(false);
  expect(await page.evaluate(() => window.__airtime!.mode)).toBe('normal');
});
