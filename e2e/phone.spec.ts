// The page on a phone and by touch (issue 11, items 1 and 2): at 390x844 with touch, nothing is
// wider than the screen (nor at 320 px), every control of the toolbar, the palette and the timeline
// can be reached and is at least 44 px tall, and taps play and record; on the timeline a touch drag
// moves a marker and a touch drag elsewhere scrubs (the timeline takes touches: touch-action none,
// else the browser claims the drag and the pointer is cancelled).
import { expect, test, type Page } from '@playwright/test';
import { choosePreset, info, openApp } from './helpers';

test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

/** Elements whose left or right edge is beyond the viewport (nothing may clip sideways); what a
 *  row that scrolls sideways holds may run past it (the row itself may not). */
const overflowing = (page: Page) => page.evaluate(() => {
  const w = document.documentElement.clientWidth;
  const inScroller = (e: Element) => {
    for (let p = e.parentElement; p; p = p.parentElement) if (getComputedStyle(p).overflowX === 'auto') return true;
    return false;
  };
  return [...document.querySelectorAll('body *')]
    .filter((e) => !e.closest('[hidden]') && e.getBoundingClientRect().width > 0 && !inScroller(e))
    .filter((e) => e.getBoundingClientRect().right > w + 0.5 || e.getBoundingClientRect().left < -0.5)
    .map((e) => `${e.tagName.toLowerCase()}${e.id ? '#' + e.id : ''}.${e.getAttribute('class') ?? ''}`)
    .slice(0, 10);
});

/** A touch drag through Chromium's own touch input (pointer events of type touch). */
async function touchDrag(page: Page, from: { x: number; y: number }, to: { x: number; y: number }, steps = 8) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from.x, y: from.y }] });
  for (let i = 1; i <= steps; i++) {
    const f = i / steps;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + (to.x - from.x) * f, y: from.y + (to.y - from.y) * f }] });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

test('at 390x844 with touch nothing clips sideways, every control is reachable and 44 px tall, and taps play and record', async ({ page }) => {
  await openApp(page);
  expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
  expect(await overflowing(page)).toEqual([]);
  // The view first, then the palette, then the timeline, down the page.
  const top = async (sel: string) => (await page.locator(sel).boundingBox())!.y;
  expect(await top('#viewport')).toBeLessThan(await top('#palette'));
  expect(await top('#palette')).toBeLessThan(await top('.timeline-svg'));
  const view = (await page.locator('#viewport').boundingBox())!;
  expect(view.width).toBeGreaterThanOrEqual(380);
  expect(view.height).toBeGreaterThanOrEqual(240);
  // Every toolbar control and the panel's buttons: visible once scrolled to, within the width, tall enough to tap.
  const controls = page.locator('.toolbar button, .toolbar select, .toolbar label.btn, .panel button, .panel input.num');
  const n = await controls.count();
  expect(n).toBeGreaterThan(12);
  for (let i = 0; i < n; i++) {
    const c = controls.nth(i);
    if (!(await c.isVisible())) continue;
    await c.scrollIntoViewIfNeeded();
    const b = (await c.boundingBox())!;
    const name = (await c.getAttribute('id')) ?? (await c.textContent());
    expect(b.x, `${name} starts on screen`).toBeGreaterThanOrEqual(0);
    expect(b.x + b.width, `${name} ends on screen`).toBeLessThanOrEqual(390.5);
    expect(b.height, `${name} is a 44 px tap target`).toBeGreaterThanOrEqual(44);
  }
  for (const id of ['#btn-play', '#btn-undo', '#btn-redo', '#speed', '#btn-export', '#btn-share', '#scene-select', '#motion-select']) {
    await expect(page.locator(id), id).toBeVisible();
  }
  // The palette's buttons are wide enough to aim at (fewer columns than the desktop's four).
  const cols = Number(await page.locator('.palette-svg').getAttribute('data-columns'));
  expect(cols).toBeLessThan(4);
  // Every text on the page is 12 px or more (Lighthouse's legible-text audit), the palette's too.
  const small = await page.evaluate(() => [...document.querySelectorAll('body *')]
    .filter((e) => [...e.childNodes].some((n) => n.nodeType === Node.TEXT_NODE && n.textContent!.trim()) && (e as HTMLElement).offsetParent !== null || e instanceof SVGTextElement)
    .filter((e) => e.getClientRects().length > 0 && parseFloat(getComputedStyle(e).fontSize) < 12)
    .map((e) => `${e.tagName}.${e.getAttribute('class')}: ${getComputedStyle(e).fontSize} "${e.textContent!.trim().slice(0, 20)}"`));
  expect(small).toEqual([]);
  // Taps: a palette press records an event; Play plays.
  await page.locator('.pbutton[data-action="stand-forward"]').scrollIntoViewIfNeeded();
  const face = (await page.locator('.pbutton[data-action="stand-forward"] .pbutton-face').boundingBox())!;
  expect(face.width).toBeGreaterThanOrEqual(100);
  await page.touchscreen.tap(face.x + face.width * 0.5, face.y + face.height * 0.5);
  await expect.poll(async () => (await info(page)).events.length).toBe(1);
  await page.locator('#btn-play').scrollIntoViewIfNeeded();
  await page.locator('#btn-play').tap();
  await expect.poll(async () => (await info(page)).time, { timeout: 20_000 }).toBeGreaterThan(0.2);

  // Down to 320 px wide, nothing clips either.
  await page.setViewportSize({ width: 320, height: 700 });
  await page.waitForTimeout(300);
  expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(320);
  expect(await overflowing(page)).toEqual([]);
});

test('by touch a timeline marker drags to a new time and a drag elsewhere scrubs the playhead', async ({ page }) => {
  await openApp(page);
  await choosePreset(page);
  await expect.poll(async () => (await info(page)).events.length).toBeGreaterThan(3);
  await expect.poll(async () => (await info(page)).playing, { timeout: 60_000 }).toBe(false);
  const before = (await info(page)).events;
  const svg = page.locator('.timeline-svg');
  await svg.scrollIntoViewIfNeeded();
  const marker = page.locator('.marker[data-index="3"]');
  const box = (await marker.boundingBox())!;
  const svgBox = (await svg.boundingBox())!;
  const pxPerS = (svgBox.width - 28) / 5;
  const at = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  await touchDrag(page, at, { x: at.x - 0.1 * pxPerS, y: at.y });
  await expect.poll(async () => (await info(page)).events[3].t).toBeLessThan(before[3].t - 0.05);
  expect((await info(page)).events[3].t).toBeGreaterThan(before[3].t - 0.15);
  expect((await info(page)).events.map((e) => e.action)).toEqual(before.map((e) => e.action));
  // Scrub: a touch drag along the axis, away from the markers, moves the playhead there.
  const axisY = svgBox.y + svgBox.height - 24;
  await touchDrag(page, { x: svgBox.x + 14 + 0.5 * pxPerS, y: axisY }, { x: svgBox.x + 14 + 1.5 * pxPerS, y: axisY });
  await expect.poll(async () => (await info(page)).time).toBeGreaterThan(1.3);
  expect((await info(page)).time).toBeLessThan(1.7);
});

test.describe('at 1280 px', () => {
  test.use({ viewport: { width: 1280, height: 800 }, hasTouch: false, isMobile: false });
  test('the toolbar is one row', async ({ page }) => {
    await openApp(page);
    const bar = (await page.locator('.toolbar').boundingBox())!;
    const play = (await page.locator('#btn-play').boundingBox())!;
    const help = (await page.locator('#btn-help').boundingBox())!;
    expect(bar.height).toBeLessThan(60);
    expect(Math.abs(help.y - play.y)).toBeLessThan(2);
    expect(help.x + help.width).toBeLessThanOrEqual(1280);
  });
});
