// Challenge links (issue 12, item 3) on the real page: the page states the goal, and after the run
// says whether its own judging of the take meets it; the same goal with another take is not met;
// the Share panel makes a challenge of the take on screen.
import { execFileSync } from 'node:child_process';
import { expect, test } from '@playwright/test';

const link = (file: string, goal: string) =>
  execFileSync(process.execPath, ['bin/airtime.mjs', 'link', file, '--base', '/', '--goal', goal], { encoding: 'utf8' }).trim();

test('a challenge link states its goal, and the page checks the take itself', async ({ page }) => {
  test.setTimeout(120_000);
  const goal = '{"stunt":"205C","within":5}';
  await page.goto(link('public/models/motions/dive-205c.json', goal));
  const banner = page.locator('#challenge');
  await expect(banner).toContainText('Challenge: enter a 205C within 5° of vertical', { timeout: 30_000 });
  await expect(banner).toContainText('Play your take');
  await page.locator('#btn-play').click();
  await expect(banner).toContainText('Met: 205C, head first', { timeout: 60_000 });
  await expect(banner).toHaveAttribute('data-met', 'true');

  // The same goal sent with 101B's motion: the link cannot make it met.
  await page.goto('about:blank');
  await page.goto(link('public/models/motions/dive-101b.json', goal));
  await expect(banner).toContainText('Challenge: enter a 205C', { timeout: 30_000 });
  await page.locator('#btn-play').click();
  await expect(banner).toContainText('Not yet: the judge calls this take 101B, not 205C', { timeout: 60_000 });
  await expect(banner).toHaveAttribute('data-met', 'false');

  // Share as a challenge: the link carries the goal this take meets.
  await page.locator('#btn-share').click();
  await page.locator('#share-challenge').check();
  const shared = await page.locator('#share-link').inputValue();
  // 101B enters 1.4° from vertical: the goal rounds that up to whole degrees.
  expect(JSON.parse(decodeURIComponent(shared.split('goal=')[1]))).toEqual({ stunt: '101B', within: 2 });
});
