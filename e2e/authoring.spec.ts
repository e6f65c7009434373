// Offline authoring (paper section 3.2) on the real page: retiming with the space bar, dragging
// markers, changing an event's parameters, timing optimization on the worker pool, undo/redo,
// share links, files, the gallery and the judge, and the autosave.
import { expect, test, type Page } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { motionToLink } from '../web/src/model/link';
import { parseMotion, serializeMotion, type Motion } from '../web/src/model/motion';
import { choosePreset, cliSim, HASH_RE, info, openApp, PRESET } from './helpers';

const DT = 0.002;
const preset = (): Motion => parseMotion(PRESET, readFileSync(PRESET, 'utf8'));
type Index = { motions: { file: string; scene: string; code?: string; name: string }[] };
/** The index the page is served (the build's copy of public/models). */
const index = async (page: Page): Promise<Index> => (await page.request.get('/models/index.json')).json();

async function takeHash(page: Page): Promise<string | null> {
  return page.evaluate(() => window.__airtime!.takeHash);
}

/** Waits until the page has a fully simulated take whose hash differs from `not`; returns it. */
async function nextTake(page: Page, not: string | null = null): Promise<string> {
  await expect.poll(async () => {
    const h = await takeHash(page);
    return h !== null && h !== not;
  }, { timeout: 30_000 }).toBe(true);
  return (await takeHash(page))!;
}

async function openPreset(page: Page): Promise<string> {
  await openApp(page);
  await choosePreset(page);
  await expect(page.locator('.marker')).toHaveCount(preset().events.length);
  const h = await nextTake(page);
  // Let the autoplay finish so later checks start from a quiet page.
  await expect.poll(async () => (await info(page)).playing, { timeout: 30_000 }).toBe(false);
  return h;
}

async function markerTimes(page: Page): Promise<number[]> {
  return page.locator('.marker').evaluateAll((els) => els.map((e) => Number(e.getAttribute('data-t'))));
}

function cliOf(events: Motion['events'], file: string): string {
  writeFileSync(file, serializeMotion({ ...preset(), events }));
  return cliSim(file).stateHash;
}

test('retiming: each Space press sets the next event\'s time, in order, and the result is one undoable edit', async ({ page }, testInfo) => {
  test.setTimeout(120_000);
  const original = await openPreset(page);
  const before = preset().events;
  await page.keyboard.press('3'); // quarter speed
  await page.locator('#btn-retime').click();
  await expect(page.locator('#retime-status')).toBeVisible();
  await expect(page.locator('#retime-status')).toContainText('crouch forward');
  expect((await info(page)).playing).toBe(true);
  // Act the dive out a little earlier than the preset's timing.
  const targets = [0.42, 1.30, 1.62, 1.86];
  const pressed: number[] = [];
  for (let k = 0; k < targets.length; k++) {
    // Polled every 10 ms: expect.poll's own intervals grow to 1 s, a quarter second of the take at
    // this speed, which once carried the last press past the preset's own time.
    await expect.poll(async () => (await info(page)).time, { timeout: 30_000, intervals: [10] }).toBeGreaterThanOrEqual(targets[k]);
    const t = (await info(page)).time;
    await page.keyboard.press('Space');
    pressed.push(t);
    if (k < targets.length - 1) await expect(page.locator('#retime-status')).toContainText(`(${k + 2}/${targets.length})`);
  }
  await expect(page.locator('#retime-status')).toBeHidden();
  const h = await nextTake(page, original);
  const times = await markerTimes(page);
  expect(times[0]).toBe(0); // the start position keeps t = 0
  for (let k = 0; k < targets.length; k++) {
    // Each event lands at the frame on screen when Space went down: at or just after the time
    // the test read (the test's own read-then-press round trip is the only lag left).
    expect(times[k + 1]).toBeGreaterThanOrEqual(pressed[k] - 1e-9);
    expect(times[k + 1] - pressed[k]).toBeLessThan(0.1);
    expect(times[k + 1]).not.toBe(before[k + 1].t);
  }
  // The order of the actions is kept.
  expect((await info(page)).events.map((e) => e.action)).toEqual(before.map((e) => e.action));
  expect(await takeHash(page)).toBe(cliOf((await info(page)).events, testInfo.outputPath('retimed.json')));
  expect(await page.evaluate(() => window.__airtime!.undoDepth)).toBe(1);
  await page.keyboard.press('Control+z');
  await expect.poll(() => takeHash(page)).toBe(original);
  expect(await markerTimes(page)).toEqual(before.map((e) => e.t));
  await page.keyboard.press('Control+Shift+z');
  await expect.poll(() => takeHash(page)).toBe(h);
});

test('retiming: two Space presses within one drawn frame get two different times, and neither is dropped', async ({ page }) => {
  test.setTimeout(120_000);
  await openPreset(page);
  const before = preset().events;
  await page.keyboard.press('3'); // quarter speed
  await page.locator('#btn-retime').click();
  await expect(page.locator('#retime-status')).toContainText('crouch forward');
  await expect.poll(async () => (await info(page)).time, { timeout: 60_000 }).toBeGreaterThan(0.3);
  // Two key presses 8 ms apart inside one task: no frame is drawn between them.
  await page.evaluate(() => {
    const space = () => window.dispatchEvent(new KeyboardEvent('keydown', { key: ' ', code: 'Space', bubbles: true }));
    space();
    const t0 = performance.now();
    while (performance.now() - t0 < 8) { /* the same frame */ }
    space();
  });
  await expect(page.locator('#retime-status')).toContainText(`(3/${before.length - 1})`, { timeout: 30_000 });
  await expect.poll(async () => (await info(page)).events.filter((e) => e.t > 0 && e.t < 1).length, { timeout: 30_000 }).toBe(2);
  const [a, b] = (await info(page)).events.filter((e) => e.t > 0).slice(0, 2);
  expect([a.action, b.action]).toEqual([before[1].action, before[2].action]);
  // 8 ms of wall time at quarter speed is 2 ms of take time: one step apart, not the same step.
  expect(b.t).toBeGreaterThan(a.t);
  expect(b.t - a.t).toBeLessThan(0.02);
  await page.keyboard.press('Escape');
});

test('dragging a marker retimes its event (snapped to the step, stopped by its neighbours); undo restores the hash', async ({ page }, testInfo) => {
  const original = await openPreset(page);
  const ev = preset().events;
  const pike = page.locator('.marker[data-index="3"]');
  const box = (await pike.boundingBox())!;
  const svgBox = (await page.locator('.timeline-svg').boundingBox())!;
  const pxPerS = (svgBox.width - 28) / 5;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 - 0.1 * pxPerS, box.y + box.height / 2, { steps: 5 });
  await page.mouse.up();
  const moved = await nextTake(page, original);
  const t = Number(await page.locator('.marker[data-index="3"]').getAttribute('data-t'));
  expect(t).toBeLessThan(ev[3].t - 0.05);
  expect(t).toBeGreaterThan(ev[3].t - 0.15);
  expect(Math.abs(t / DT - Math.round(t / DT))).toBeLessThan(1e-6);
  expect(moved).toBe(cliOf((await info(page)).events, testInfo.outputPath('dragged.json')));

  // Far to the right: it stops at the next event's time.
  const b2 = (await page.locator('.marker[data-index="3"]').boundingBox())!;
  await page.mouse.move(b2.x + b2.width / 2, b2.y + b2.height / 2);
  await page.mouse.down();
  await page.mouse.move(b2.x + b2.width / 2 + 1.5 * pxPerS, b2.y + b2.height / 2, { steps: 8 });
  await page.mouse.up();
  await nextTake(page, moved);
  expect((await info(page)).events[3].t).toBe(ev[4].t);
  expect((await info(page)).events.map((e) => e.action)).toEqual(ev.map((e) => e.action));

  await page.locator('#btn-undo').click();
  await expect.poll(() => takeHash(page)).toBe(moved);
  await page.keyboard.press('Control+z');
  await expect.poll(() => takeHash(page)).toBe(original);
  expect(await markerTimes(page)).toEqual(ev.map((e) => e.t));
});

test('selecting a marker and pressing in its button changes its parameters and the result', async ({ page }, testInfo) => {
  const original = await openPreset(page);
  const marker = page.locator('.marker[data-index="2"]');
  await marker.click();
  await expect(marker).toHaveClass(/armed/);
  const cross = page.locator('.pbutton[data-action="takeoff-forward"] .crosshair');
  await expect(cross).toHaveCount(1);
  await expect(page.locator('#event-detail')).toContainText('takeoff forward');
  const face = (await page.locator('.pbutton[data-action="takeoff-forward"] .pbutton-face').boundingBox())!;
  await page.mouse.click(face.x + 0.2 * face.width, face.y + 0.35 * face.height);
  const edited = await nextTake(page, original);
  await expect(page.locator('.marker')).toHaveCount(preset().events.length); // changed, not added
  expect(Number(await marker.getAttribute('data-x'))).toBeCloseTo(0.2, 1);
  expect(Number(await marker.getAttribute('data-y'))).toBeCloseTo(0.65, 1);
  expect(Number(await cross.getAttribute('data-x'))).toBeCloseTo(0.2, 1);
  expect(Number(await marker.getAttribute('data-t'))).toBe(preset().events[2].t);
  expect(edited).not.toBe(original);
  expect(edited).toBe(cliOf((await info(page)).events, testInfo.outputPath('edited.json')));
  await page.keyboard.press('Control+z');
  await expect.poll(() => takeHash(page)).toBe(original);
  expect(Number(await marker.getAttribute('data-x'))).toBe(preset().events[2].x);
});

test('delete and insert events; redo replays the edit', async ({ page }) => {
  const original = await openPreset(page);
  await page.locator('.marker[data-index="3"]').click();
  await page.keyboard.press('Delete');
  await expect(page.locator('.marker')).toHaveCount(4);
  expect((await info(page)).events.map((e) => e.action)).not.toContain('pike');
  const deleted = await nextTake(page, original);
  await page.keyboard.press('Control+z');
  await expect(page.locator('.marker')).toHaveCount(5);
  await expect.poll(() => takeHash(page)).toBe(original);
  await page.keyboard.press('Control+y');
  await expect.poll(() => takeHash(page)).toBe(deleted);
  await expect(page.locator('.marker')).toHaveCount(4);

  // Scrub the playhead to ~1.7 s (paused), then press tuck: inserted at the playhead.
  await page.keyboard.press('Escape');
  const svgBox = (await page.locator('.timeline-svg').boundingBox())!;
  const x = svgBox.x + 14 + (1.7 / 5) * (svgBox.width - 28);
  await page.mouse.click(x, svgBox.y + 90);
  await expect.poll(async () => Math.abs((await info(page)).time - 1.7)).toBeLessThan(0.02);
  const at = (await info(page)).time;
  const face = (await page.locator('.pbutton[data-action="tuck"] .pbutton-face').boundingBox())!;
  await page.mouse.click(face.x + face.width / 2, face.y + face.height / 2);
  await expect(page.locator('.marker[data-action="tuck"]')).toHaveCount(1);
  expect(Number(await page.locator('.marker[data-action="tuck"]').getAttribute('data-t'))).toBeCloseTo(at, 6);
  await nextTake(page, deleted);
});

test('timing optimization on the worker pool never makes the cost worse and moves the event to the cheapest plotted sample', async ({ page }, testInfo) => {
  test.setTimeout(120_000);
  const motion = preset();
  const late = { ...motion, name: 'late extension', events: motion.events.map((e, i) => (i === 4 ? { ...e, t: Number((e.t + 0.08).toFixed(3)) } : e)) };
  const link = motionToLink(late, `${testInfo.project.use.baseURL}/`);
  await page.goto(link);
  await page.waitForFunction(() => window.__airtime?.ready === true, null, { timeout: 30_000 });
  const before = await nextTake(page);
  const costBefore = await page.evaluate(() => window.__airtime!.takeCost);
  expect(costBefore).not.toBeNull();
  expect((await page.evaluate(() => window.__airtime!.poolSize))).toBeGreaterThanOrEqual(1);

  await page.locator('.marker[data-index="4"]').click();
  await page.locator('#opt-samples').fill('13');
  await page.locator('#opt-range').fill('0.12');
  await page.locator('#btn-optimize').click();
  await expect.poll(() => page.evaluate(() => window.__airtime!.optimizing), { timeout: 5_000 }).toBe(false);
  const after = await nextTake(page, before);
  const points = await page.locator('.curve-point').evaluateAll((els) =>
    els.map((e) => ({ t: Number(e.getAttribute('data-t')), cost: e.getAttribute('data-cost') === '' ? null : Number(e.getAttribute('data-cost')), best: e.getAttribute('data-best') === 'true' })));
  expect(points.length).toBeGreaterThanOrEqual(13);
  const valid = points.filter((p) => p.cost !== null);
  expect(valid.length).toBeGreaterThan(5);
  const min = valid.reduce((a, b) => (b.cost! < a.cost! ? b : a));
  const current = points.find((p) => p.t === late.events[4].t)!;
  expect(current.cost).toBeCloseTo(costBefore!, 12); // the current timing is one of the samples
  expect(min.cost!).toBeLessThan(current.cost!);
  expect(points.filter((p) => p.best)).toEqual([min]);
  const moved = (await info(page)).events[4];
  expect(moved.t).toBe(min.t);
  const costAfter = await page.evaluate(() => window.__airtime!.takeCost);
  expect(costAfter!).toBeLessThanOrEqual(costBefore!);
  expect(costAfter!).toBeCloseTo(min.cost!, 12);
  expect(after).toBe(cliOf((await info(page)).events, testInfo.outputPath('optimized.json')));

  // The take before is the ghost, replaying beside the new one; the toggle hides it.
  expect(await page.evaluate(() => window.__airtime!.ghostSteps)).toBeGreaterThan(0);
  await expect.poll(() => page.evaluate(() => window.__airtime!.ghostVisible)).toBe(true);
  await expect(page.locator('#ghost-legend')).toBeVisible();
  const g = await page.evaluate(() => window.__airtime!.projectGhost('torso'));
  const c = await page.evaluate(() => window.__airtime!.project('torso'));
  expect(g?.visible).toBe(true);
  expect(Math.hypot(g!.x - c!.x, g!.y - c!.y)).toBeGreaterThan(10);
  await page.locator('#ghost-toggle').uncheck();
  await expect.poll(() => page.evaluate(() => window.__airtime!.ghostVisible)).toBe(false);

  await page.keyboard.press('Control+z');
  await expect.poll(() => takeHash(page)).toBe(before);
  expect((await info(page)).events[4].t).toBe(late.events[4].t);
});

test('a share link opened in a fresh page gives the same final hash as the page and the CLI', async ({ page, browser }) => {
  const original = await openPreset(page);
  await page.locator('.marker[data-index="3"]').click();
  await page.locator('.marker[data-index="3"]').press('ArrowRight'); // nudge one step: an edited take
  const edited = await nextTake(page, original);
  await page.locator('#btn-share').click();
  await expect(page.locator('#share-panel')).toBeVisible();
  const link = await page.locator('#share-link').inputValue();
  expect(link).toContain('#motion=');
  expect(cliSim(link).stateHash).toBe(edited);

  const fresh = await (await browser.newContext()).newPage();
  await fresh.goto(link);
  await fresh.waitForFunction(() => window.__airtime?.ready === true, null, { timeout: 30_000 });
  expect(await nextTake(fresh)).toBe(edited);
  expect((await info(fresh)).events).toEqual((await info(page)).events);
  await expect(fresh.locator('#status-message')).toContainText('share link');
  await fresh.context().close();
});

test('a corrupt link shows what is wrong and keeps the motion on screen', async ({ page, browser }) => {
  const original = await openPreset(page);
  const events = (await info(page)).events;
  const good = motionToLink(preset(), 'http://x/');
  const cut = good.slice(good.indexOf('#'), good.length - 12); // truncated
  await page.evaluate((h) => { location.hash = h; }, cut);
  const banner = page.locator('#error-banner');
  await expect(banner).toBeVisible();
  await expect(banner).toContainText('share link');
  await expect(banner).toContainText('unchanged');
  expect((await info(page)).events).toEqual(events);
  expect(await takeHash(page)).toBe(original);

  // Hand-edited: characters a link cannot hold; hostile: markup in a name is text, never HTML.
  const fresh = await (await browser.newContext()).newPage();
  await fresh.goto('/#motion=' + 'A'.repeat(40) + '!!');
  await fresh.waitForFunction(() => window.__airtime?.ready === true, null, { timeout: 30_000 });
  await expect(fresh.locator('#error-banner')).toContainText('characters a link cannot contain');
  expect((await info(fresh)).events).toEqual([]);
  const evil = { ...preset(), name: '<img src=x onerror="window.__pwned=1">' };
  await fresh.goto(motionToLink(evil, `${new URL(fresh.url()).origin}/`));
  await fresh.waitForFunction(() => window.__airtime?.ready === true, null, { timeout: 30_000 });
  await expect(fresh.locator('#take-name')).toHaveText(evil.name);
  expect(await fresh.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
  expect(await fresh.locator('img').count()).toBe(0);
  await fresh.context().close();
});

test('a saved file re-opened gives the same hash; a broken file is refused and the motion kept', async ({ page }, testInfo) => {
  const original = await openPreset(page);
  await page.locator('.marker[data-index="4"]').click();
  await page.locator('.marker[data-index="4"]').press('Shift+ArrowLeft'); // 10 steps earlier
  const edited = await nextTake(page, original);
  const download = page.waitForEvent('download');
  await page.locator('#btn-export').click();
  const file = testInfo.outputPath('saved.json');
  await (await download).saveAs(file);
  expect(cliSim(file).stateHash).toBe(edited);

  await page.locator('#btn-clear').click();
  await expect(page.locator('.marker')).toHaveCount(0);
  const cleared = await nextTake(page, edited);
  await page.locator('#import-file').setInputFiles(file);
  await expect(page.locator('.marker')).toHaveCount(5);
  expect(await nextTake(page, cleared)).toBe(edited);

  const broken = testInfo.outputPath('broken.json');
  const m = JSON.parse(readFileSync(file, 'utf8'));
  m.events[2].x = 7;
  writeFileSync(broken, JSON.stringify(m));
  await page.locator('#import-file').setInputFiles(broken);
  await expect(page.locator('#error-banner')).toContainText('broken.json');
  await expect(page.locator('#error-banner')).toContainText('events[2].x');
  expect(await takeHash(page)).toBe(edited);
  await expect(page.locator('.marker')).toHaveCount(5);
  await page.locator('#import-file').setInputFiles({ name: 'huge.json', mimeType: 'application/json', buffer: Buffer.alloc(300 * 1024, 32) });
  await expect(page.locator('#error-banner')).toContainText('huge.json');
  await expect(page.locator('#error-banner')).toContainText('KiB');
  expect(await takeHash(page)).toBe(edited);
});

test('the gallery lists the presets by number with names and DD; playing one shows the judge\'s verdict with its code', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  await page.keyboard.press('g');
  const items = page.locator('.gallery-item');
  const idx = await index(page);
  await expect(items).toHaveCount(idx.motions.length);
  // The paper's platform dives but 303B and 407C (README), beside the other sports' presets.
  expect(idx.motions.filter((m) => m.scene === 'platform-5m').length).toBe(26);
  const codes = await items.evaluateAll((els) => els.map((e) => e.getAttribute('data-code')));
  expect([...codes].sort()).toEqual(idx.motions.map((m) => m.code!).sort());
  await expect(page.locator('.gallery-item[data-code="101B"]')).toContainText('forward dive pike');
  await expect(page.locator('.gallery-item[data-code="101B"]')).toContainText('DD 1.3');
  for (const code of ['105B', '201B']) {
    const entry = idx.motions.find((m) => m.code?.toUpperCase() === code);
    expect(entry, `a ${code} preset in the index`).toBeDefined();
    const cli = JSON.parse(execFileSync(process.execPath, ['bin/airtime.mjs', 'sim', `public/models/${entry!.file}`], { encoding: 'utf8' }).trim());
    if (!(await page.locator('#gallery').isVisible())) await page.locator('#btn-gallery').click();
    await page.locator(`.gallery-item[data-code="${code}"]`).click();
    await expect(page.locator('#gallery')).toBeHidden();
    await expect.poll(async () => (await info(page)).playing, { timeout: 20_000 }).toBe(true);
    const verdict = page.locator('#judge-verdict');
    // Not before the dive is over: the verdict waits for the end of the run.
    expect(await verdict.getAttribute('data-code')).toBe('');
    await expect(verdict).toHaveAttribute('data-code', cli.judge.code, { timeout: 30_000 });
    expect(cli.judge.code).toBe(code);
    await expect(verdict).toContainText(cli.judge.name);
    await expect(verdict).toContainText(`DD ${cli.judge.dd.toFixed(1)}`);
    expect(await takeHash(page)).toBe(cli.stateHash);
  }
});

test('the motion is autosaved and restored after a reload (a link in the URL wins)', async ({ page }, testInfo) => {
  const original = await openPreset(page);
  await page.locator('.marker[data-index="2"]').click();
  await page.locator('.marker[data-index="2"]').press('ArrowLeft');
  const edited = await nextTake(page, original);
  const events = (await info(page)).events;
  await page.waitForTimeout(700); // the autosave is debounced
  await page.reload();
  await page.waitForFunction(() => window.__airtime?.ready === true, null, { timeout: 30_000 });
  expect(await nextTake(page)).toBe(edited);
  expect((await info(page)).events).toEqual(events);
  await expect(page.locator('#status-message')).toContainText('Restored');
  await expect(page.locator('#status-message')).toContainText(preset().name);

  const other = { ...preset(), name: 'from a link', events: preset().events.slice(0, 3) };
  await page.goto('about:blank');
  await page.goto(motionToLink(other, `${testInfo.project.use.baseURL}/`));
  await page.waitForFunction(() => window.__airtime?.ready === true, null, { timeout: 30_000 });
  await expect(page.locator('.marker')).toHaveCount(3);
  await expect(page.locator('#take-name')).toHaveText('from a link');
  expect(await takeHash(page)).toMatch(HASH_RE);
});
