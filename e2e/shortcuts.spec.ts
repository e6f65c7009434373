// The key table on the real page: the legend is written from it, Space in a text field types
// instead of playing, Space after clicking a button still plays and pauses, and a button reached
// with Tab keeps Space.
import { expect, test } from '@playwright/test';
import { info, openApp, playPreset } from './helpers';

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

test('a button reached with Tab keeps Space and Enter: they press it, and do not play', async ({ page }) => {
  await openApp(page);
  await page.locator('#viewport').click({ position: { x: 5, y: 5 } });
  // Tab through the toolbar to the Gallery button (the keyboard's focus, with its ring).
  for (let i = 0; i < 40 && (await page.evaluate(() => document.activeElement?.id)) !== 'btn-gallery'; i++) await page.keyboard.press('Tab');
  expect(await page.evaluate(() => document.activeElement?.matches(':focus-visible') && document.activeElement.id)).toBe('btn-gallery');
  await page.keyboard.press('Space');
  await expect(page.locator('#btn-gallery')).toHaveAttribute('aria-expanded', 'true');
  await page.waitForTimeout(300);
  expect((await info(page)).playing).toBe(false);
});

test('transport keys: Home, arrows a frame (Shift: 10), End, J back, K pause, L on; arrows aim inside a focused palette button', async ({ page }) => {
  test.setTimeout(120_000);
  await playPreset(page);
  const time = async () => (await info(page)).time;
  const dt = 0.002;
  const frame = Math.round(1 / 60 / dt) * dt;
  await page.locator('#viewport').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Home');
  await expect.poll(time).toBe(0);
  for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
  await expect.poll(time).toBeCloseTo(3 * frame, 6);
  await page.keyboard.press('Shift+ArrowRight');
  await expect.poll(time).toBeCloseTo(13 * frame, 6);
  await page.keyboard.press('ArrowLeft');
  await expect.poll(time).toBeCloseTo(12 * frame, 6);
  await page.keyboard.press('End');
  const end = (await page.evaluate(() => window.__airtime!.takeSteps)) * dt;
  await expect.poll(time).toBeCloseTo(end, 6);
  // J plays backward from the end, K stops it, L plays on.
  await page.keyboard.press('j');
  await expect.poll(time, { timeout: 20_000 }).toBeLessThan(end - 0.1);
  await page.keyboard.press('k');
  await expect.poll(async () => (await info(page)).playing).toBe(false);
  await page.waitForTimeout(300); // the last backward seek, if one was out, lands
  const paused = await time();
  await page.waitForTimeout(400);
  expect(await time()).toBe(paused);
  await page.keyboard.press('l');
  await expect.poll(time, { timeout: 20_000 }).toBeGreaterThan(paused + 0.05);
  await page.keyboard.press('k');
  // A focused palette button: the arrows move its aim (0.05 a press, Shift 0.2), Enter presses there.
  await page.locator('#btn-clear').click();
  await expect.poll(async () => (await info(page)).events.length).toBe(0);
  // The palette takes presses again once the cleared take is back from the worker.
  await expect.poll(() => page.evaluate(() => window.__airtime!.busy), { timeout: 30_000 }).toBe(false);
  const button = page.locator('.pbutton[data-action="stand-forward"]');
  await button.focus();
  await page.keyboard.press('Shift+ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowDown');
  await expect(page.locator('.palette-readout')).toHaveText(/x 0\.75\s+y 0\.45/);
  await page.keyboard.press('Enter');
  await expect.poll(async () => (await info(page)).events.length).toBe(1);
  const e = (await info(page)).events[0];
  expect([e.action, e.x, e.y]).toEqual(['stand-forward', 0.75, 0.45]);
  // The very corner of a button (x 0, y 1) is inside it: the press counts, with those values.
  await page.locator('.pbutton[data-action="crouch-forward"]').focus();
  for (let i = 0; i < 3; i++) await page.keyboard.press('Shift+ArrowLeft');
  for (let i = 0; i < 3; i++) await page.keyboard.press('Shift+ArrowUp');
  await expect(page.locator('.palette-readout')).toHaveText(/x 0\.00\s+y 1\.00/);
  await page.keyboard.press('Enter');
  await expect.poll(async () => (await info(page)).events.length).toBe(2);
  const corner = (await info(page)).events.find((ev) => ev.action === 'crouch-forward')!;
  expect([corner.x, corner.y]).toEqual([0, 1]);
});

test('help: ? opens the keys and the 30-second tour, Esc closes it and gives the focus back to its opener (the gallery too); Open by keyboard', async ({ page }) => {
  await openApp(page);
  await page.locator('#btn-help').click();
  const help = page.locator('#help-panel');
  await expect(help).toBeVisible();
  await expect(help).toContainText('Airtime in 30 seconds');
  await expect(help).toContainText('takeoff forward');
  await expect(help.locator('#help-keys')).toContainText('J / K / L play back / pause / play on');
  await expect(page.locator('#help-close')).toBeFocused();
  await page.keyboard.press('Escape');
  await expect(help).toBeHidden();
  await expect(page.locator('#btn-help')).toBeFocused();
  // The key, from anywhere but a text field.
  await page.locator('#viewport').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Shift+?');
  await expect(help).toBeVisible();
  await page.locator('#help-close').click();
  await expect(help).toBeHidden();
  // The gallery gives the focus back to its button too; Open is reachable by keyboard.
  await page.locator('#btn-gallery').focus();
  await page.keyboard.press('Enter');
  await expect(page.locator('#gallery')).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(page.locator('#gallery')).toBeHidden();
  await expect(page.locator('#btn-gallery')).toBeFocused();
  await page.locator('#btn-open').focus();
  const chooser = page.waitForEvent('filechooser');
  await page.keyboard.press('Enter');
  expect((await chooser).isMultiple()).toBe(false);
});

test('the selected event\'s t, x and y as fields; Ctrl+C and Ctrl+V copy it to the playhead', async ({ page }) => {
  test.setTimeout(120_000);
  await playPreset(page);
  const before = (await info(page)).events;
  await page.locator('.marker[data-index="2"]').click();
  const t = page.locator('#event-detail input[data-field="t"]');
  await expect(t).toHaveValue(String(before[2].t));
  const want = Number((before[2].t + 0.05).toFixed(3));
  await t.fill(String(want));
  await t.press('Enter');
  await expect.poll(async () => (await info(page)).events[2].t).toBeCloseTo(want, 6);
  await page.locator('#event-detail input[data-field="x"]').fill('0.25');
  await page.locator('#event-detail input[data-field="x"]').press('Enter');
  await expect.poll(async () => (await info(page)).events[2].x).toBe(0.25);
  // Copy it, and paste at 0.1 s: a new event of the same button and parameters there.
  await page.locator('.marker[data-index="2"]').click();
  await page.keyboard.press('Control+c');
  await page.locator('#viewport').click({ position: { x: 5, y: 5 } }); // the marker's focus would take the arrows (a nudge)
  await page.keyboard.press('Home');
  for (let i = 0; i < 6; i++) await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await info(page)).time).toBeGreaterThan(0.09);
  await page.keyboard.press('Control+v');
  await expect.poll(async () => (await info(page)).events.length).toBe(before.length + 1);
  const pasted = (await info(page)).events.find((e) => e.t > 0.05 && e.t < 0.15)!;
  expect([pasted.action, pasted.x]).toEqual([before[2].action, 0.25]);
});

test('the playhead is a keyboard slider: focused, the arrows move it and it reads its time out', async ({ page }) => {
  await playPreset(page);
  const playhead = page.locator('.timeline-playhead');
  await expect(playhead).toHaveAttribute('role', 'slider');
  await page.keyboard.press('Home');
  await playhead.focus();
  await page.keyboard.press('Shift+ArrowRight');
  await expect.poll(async () => (await info(page)).time).toBeGreaterThan(0.1);
  await expect(playhead).toHaveAttribute('aria-valuetext', /^0\.1\d\d s$/);
  expect(Number(await playhead.getAttribute('aria-valuemax'))).toBeGreaterThan(2);
});

test('a loop range: [ and ] at the playhead, playback wraps inside it, \\ clears it', async ({ page }) => {
  test.setTimeout(120_000);
  await playPreset(page);
  const time = async () => (await info(page)).time;
  await page.locator('#viewport').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Home');
  for (let i = 0; i < 2; i++) await page.keyboard.press('Shift+ArrowRight');
  await expect.poll(time).toBeGreaterThan(0.3);
  await page.keyboard.press('[');
  for (let i = 0; i < 2; i++) await page.keyboard.press('Shift+ArrowRight');
  await expect.poll(time).toBeGreaterThan(0.6);
  await page.keyboard.press(']');
  const band = page.locator('.timeline-loop');
  await expect(band).toHaveAttribute('visibility', 'visible');
  const from = Number(await band.getAttribute('data-from')), to = Number(await band.getAttribute('data-to'));
  expect(to - from).toBeCloseTo(0.32, 2);
  await page.keyboard.press('l');
  // Over two seconds of play the playhead stays inside the loop and comes round again.
  const seen: number[] = [];
  for (let i = 0; i < 20; i++) {
    seen.push(await time());
    await page.waitForTimeout(100);
  }
  expect(Math.max(...seen)).toBeLessThanOrEqual(to + 0.05);
  expect(Math.min(...seen.slice(5))).toBeGreaterThanOrEqual(from - 1e-9);
  expect(seen.some((t, i) => i > 0 && t < seen[i - 1])).toBe(true); // it wrapped
  await page.keyboard.press('\\');
  await expect(band).toHaveAttribute('visibility', 'hidden');
  await page.keyboard.press('k');
});

test('timeline zoom: the wheel zooms the time axis about the pointer, Shift+wheel pans, a double-click fits the take', async ({ page }) => {
  await playPreset(page);
  const svg = page.locator('.timeline-svg');
  const box = (await svg.boundingBox())!;
  const all = await page.locator('.marker').count();
  const view = async () => ((await svg.getAttribute('data-view')) ?? '0 5').split(' ').map(Number);
  // Zoom in about 1 s (a fifth of the 5 s axis).
  await page.mouse.move(box.x + 14 + 0.2 * (box.width - 28), box.y + 40);
  for (let i = 0; i < 6; i++) await page.mouse.wheel(0, -100);
  await expect.poll(async () => { const [a, b] = await view(); return b - a; }).toBeLessThan(1.5);
  const [a, b] = await view();
  expect(a).toBeLessThan(1);
  expect(b).toBeGreaterThan(1);
  expect(await page.locator('.marker').count()).toBeLessThan(all); // markers outside the window are not drawn
  await page.keyboard.down('Shift');
  await page.mouse.wheel(0, 100);
  await page.keyboard.up('Shift');
  await expect.poll(async () => (await view())[0]).toBeGreaterThan(a);
  await svg.dblclick({ position: { x: 20, y: 95 } });
  await expect.poll(view).toEqual([0, 5]);
  await expect(page.locator('.marker')).toHaveCount(all);
});
