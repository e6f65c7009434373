// Offline authoring on the aerials site (the issue: "every diving feature works unchanged on
// skiing"): retiming with Space, dragging a marker and undo, timing optimization with its cost
// curve and ghost, a saved file opened back and a share link reopened. The preset is the index's
// first aerials-site jump, read at test time (its events are being re-authored): every expectation
// is computed from its file or by the CLI, never written down here.
import { expect, test, type Page } from '@playwright/test';
import { readFileSync, writeFileSync } from 'node:fs';
import { motionToLink } from '../web/src/model/link';
import { parseMotion, serializeMotion, type Motion } from '../web/src/model/motion';
import { cliOptimize, cliSim, info, markerTimes, nextTake, takeHash, timelinePoint } from './helpers';

const DT = 0.002;
const index = JSON.parse(readFileSync('public/models/index.json', 'utf8')) as { motions: { file: string; scene: string; code?: string }[] };
const presetFile = `public/models/${index.motions.find((m) => m.scene === 'aerials-site')!.file}`;
const preset = (): Motion => parseMotion(presetFile, readFileSync(presetFile, 'utf8'));
/** The scene's take length when the motion does not set one (aerials-site.json). */
const duration = (m: Motion) => m.duration ?? 12;

function cliOf(motion: Motion, events: Motion['events'], file: string): string {
  writeFileSync(file, serializeMotion({ ...motion, events }));
  return cliSim(file).stateHash;
}

/** Opens `motion` through a share link (loaded paused at t = 0) and waits for its simulated take. */
async function openMotion(page: Page, motion: Motion): Promise<string> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(motionToLink(motion, `${test.info().project.use.baseURL}/`));
  await page.waitForFunction(() => window.__airtime?.ready === true, null, { timeout: 30_000 });
  await expect(page.locator('#scene-name')).toHaveText('Aerials site');
  await expect(page.locator('.marker')).toHaveCount(motion.events.length);
  const h = await nextTake(page);
  expect(errors, 'uncaught page errors').toEqual([]);
  return h;
}

/** The event (after t = 0) with the most room on both sides: the one to drag or nudge. */
function roomiest(events: Motion['events']): number {
  let best = 1;
  let room = -1;
  for (let i = 1; i < events.length; i++) {
    const r = Math.min(events[i].t - events[i - 1].t, (events[i + 1]?.t ?? events[i].t + 10) - events[i].t);
    if (r > room) [best, room] = [i, r];
  }
  return best;
}

test('retiming a jump: each Space press gives the next event the time on screen; the take resimulates; undo restores it', async ({ page }, testInfo) => {
  test.setTimeout(240_000);
  const motion = preset();
  const original = await openMotion(page, motion);
  expect(original).toBe(cliSim(presetFile).stateHash);
  const before = motion.events;
  const fixed = before.filter((e) => Math.round(e.t / DT) === 0).length;
  const queue = before.slice(fixed);
  expect(queue.length).toBeGreaterThan(0);
  await page.locator('#btn-retime').click();
  await expect(page.locator('#retime-status')).toBeVisible();
  expect(await page.evaluate(() => window.__airtime!.mode)).toBe('retime');
  expect((await info(page)).playing).toBe(true);
  // Each event a little later than the preset's timing.
  // Real time down the in-run, then quarter speed to act the jump out (as the diving test does).
  await expect.poll(async () => (await info(page)).time, { timeout: 60_000 }).toBeGreaterThanOrEqual(Math.max(0, queue[0].t - 0.5));
  await page.keyboard.press('3');
  expect(await page.evaluate(() => window.__airtime!.speed)).toBe(0.25);
  const pressed: number[] = [];
  for (let k = 0; k < queue.length; k++) {
    const target = queue[k].t + 0.04;
    await expect.poll(async () => (await info(page)).time, { timeout: 60_000, intervals: [10] }).toBeGreaterThanOrEqual(target); // as in authoring.spec
    pressed.push((await info(page)).time);
    await page.keyboard.press('Space');
    if (k < queue.length - 1) await expect(page.locator('#retime-status')).toContainText(`(${k + 2}/${queue.length})`);
  }
  await expect(page.locator('#retime-status')).toBeHidden();
  const retimed = await nextTake(page, original);
  const events = (await info(page)).events;
  expect(events.map((e) => e.action)).toEqual(before.map((e) => e.action)); // the order is kept
  expect(events.slice(0, fixed)).toEqual(before.slice(0, fixed)); // the start keeps t = 0
  for (let k = 0; k < queue.length; k++) {
    const t = events[fixed + k].t;
    expect(t).toBeGreaterThanOrEqual(pressed[k] - 1e-9);
    expect(t - pressed[k]).toBeLessThan(0.1);
    expect(t).not.toBe(queue[k].t);
  }
  expect(retimed).toBe(cliOf(motion, events, testInfo.outputPath('retimed.json')));
  await page.keyboard.press('End');
  await expect(page.locator('#judge-verdict')).toContainText('s in the air');
  expect(await page.evaluate(() => window.__airtime!.undoDepth)).toBe(1);
  await page.keyboard.press('Control+z');
  await expect.poll(() => takeHash(page)).toBe(original);
  expect(await markerTimes(page)).toEqual(before.map((e) => e.t));
  await page.keyboard.press('Control+Shift+z');
  await expect.poll(() => takeHash(page)).toBe(retimed);
});

test('dragging a jump\'s marker retimes its event to the step; undo restores the time and the hash', async ({ page }, testInfo) => {
  test.setTimeout(120_000);
  const motion = preset();
  const original = await openMotion(page, motion);
  const ev = motion.events;
  const i = roomiest(ev);
  const marker = page.locator(`.marker[data-index="${i}"]`);
  const box = (await marker.boundingBox())!;
  const { pxPerS } = await timelinePoint(page, 0, duration(motion));
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 - 0.1 * pxPerS, box.y + box.height / 2, { steps: 5 });
  await page.mouse.up();
  const moved = await nextTake(page, original);
  const t = Number(await marker.getAttribute('data-t'));
  expect(t).toBeLessThan(ev[i].t - 0.05);
  expect(t).toBeGreaterThan(ev[i].t - 0.15);
  expect(Math.abs(t / DT - Math.round(t / DT))).toBeLessThan(1e-6);
  const events = (await info(page)).events;
  expect(events.map((e) => e.action)).toEqual(ev.map((e) => e.action));
  expect(moved).toBe(cliOf(motion, events, testInfo.outputPath('dragged.json')));
  await page.locator('#btn-undo').click();
  await expect.poll(() => takeHash(page)).toBe(original);
  expect(await markerTimes(page)).toEqual(ev.map((e) => e.t));
  await page.keyboard.press('Control+Shift+z');
  await expect.poll(() => takeHash(page)).toBe(moved);
});

test('optimizing an event\'s timing draws the landing-cost curve the CLI computes, moves the event to the cheapest sample and shows the ghost', async ({ page }, testInfo) => {
  test.setTimeout(240_000);
  const motion = preset();
  // The landing press (else the last one); shifted until the CLI finds a cheaper time than the current.
  const li = motion.events.findIndex((e) => e.action === 'landing');
  const i = li > 0 ? li : motion.events.length - 1;
  const range = 0.12;
  const samples = 9;
  let late: Motion | undefined;
  let cli: ReturnType<typeof cliOptimize> | undefined;
  for (const shift of [0, 0.06, -0.06, 0.1, -0.1]) {
    const m = { ...motion, name: 'optimize me', events: motion.events.map((e, k) => (k === i ? { ...e, t: Number((e.t + shift).toFixed(3)) } : e)) };
    const file = testInfo.outputPath(`shifted${shift}.json`);
    writeFileSync(file, serializeMotion(m));
    const r = cliOptimize(file, i, range, samples);
    if (r.best && r.best.t !== r.previous.t) {
      [late, cli] = [m, r];
      break;
    }
  }
  expect(cli, 'a timing of the event the CLI can improve on').toBeDefined();
  const before = await openMotion(page, late!);
  await page.locator(`.marker[data-index="${i}"]`).click();
  await page.locator('#opt-samples').fill(String(samples));
  await page.locator('#opt-range').fill(String(range));
  await page.locator('#btn-optimize').click();
  await expect.poll(() => page.evaluate(() => window.__airtime!.optimizing), { timeout: 120_000 }).toBe(false);
  const after = await nextTake(page, before);
  const points = await page.locator('.curve-point').evaluateAll((els) =>
    els.map((e) => ({ t: Number(e.getAttribute('data-t')), cost: e.getAttribute('data-cost') === '' ? null : Number(e.getAttribute('data-cost')), best: e.getAttribute('data-best') === 'true' })));
  // The page's samples are the CLI's: the same times and costs (the same simulation).
  expect(points.map((p) => p.t)).toEqual(cli!.samples.map((p) => p.t));
  for (let k = 0; k < points.length; k++) {
    if (cli!.samples[k].cost === null) expect(points[k].cost).toBeNull();
    else expect(points[k].cost!).toBeCloseTo(cli!.samples[k].cost!, 9);
  }
  expect(points.filter((p) => p.best).map((p) => p.t)).toEqual([cli!.best!.t]);
  const valid = points.filter((p) => p.cost !== null);
  expect(Math.min(...valid.map((p) => p.cost!))).toBeCloseTo(cli!.best!.cost, 9);
  expect((await info(page)).events[i].t).toBe(cli!.best!.t);
  await expect(page.locator('#opt-result')).toContainText('The ghost shows the take before');
  expect(after).toBe(cliOf(late!, (await info(page)).events, testInfo.outputPath('optimized.json')));

  // The take before is the ghost: on screen beside the new take once their motions part.
  expect(await page.evaluate(() => window.__airtime!.ghostSteps)).toBeGreaterThan(0);
  await expect(page.locator('#ghost-legend')).toBeVisible();
  await page.locator('#btn-play').click(); // pause the replay the optimization started
  // Near the take's end: the scene's run-end rule (1 s after the landing window) may end it before
  // the motion's duration.
  const takeEnd = (await page.evaluate(() => window.__airtime!.takeSteps)) * DT;
  const end = await timelinePoint(page, takeEnd - 0.3, duration(late!));
  await page.mouse.click(end.x, end.y);
  await expect.poll(async () => (await info(page)).time, { timeout: 20_000 }).toBeGreaterThan(takeEnd - 0.4);
  await expect.poll(() => page.evaluate(() => window.__airtime!.ghostVisible)).toBe(true);
  // The camera follows the skier with a lag: once it has caught up after the seek, both are in view.
  await expect.poll(async () => (await page.evaluate(() => window.__airtime!.projectGhost('torso')))?.visible, { timeout: 10_000 }).toBe(true);
  const g = await page.evaluate(() => window.__airtime!.projectGhost('torso'));
  const c = await page.evaluate(() => window.__airtime!.project('torso'));
  expect(c?.visible).toBe(true);
  expect(Math.hypot(g!.x - c!.x, g!.y - c!.y)).toBeGreaterThan(10);
  await page.locator('#ghost-toggle').uncheck();
  await expect.poll(() => page.evaluate(() => window.__airtime!.ghostVisible)).toBe(false);
  await page.keyboard.press('Control+z');
  await expect.poll(() => takeHash(page)).toBe(before);
  expect((await info(page)).events[i].t).toBe(late!.events[i].t);
});

test('a jump saved to a file and opened back gives the same hash as the page and the CLI', async ({ page }, testInfo) => {
  test.setTimeout(120_000);
  const motion = preset();
  const original = await openMotion(page, motion);
  const i = roomiest(motion.events);
  await page.locator(`.marker[data-index="${i}"]`).click();
  await page.locator(`.marker[data-index="${i}"]`).press('Shift+ArrowLeft'); // 10 steps earlier
  const edited = await nextTake(page, original);
  expect((await info(page)).events[i].t).toBeCloseTo(motion.events[i].t - 10 * DT, 9);
  const download = page.waitForEvent('download');
  await page.locator('#btn-export').click();
  const file = testInfo.outputPath('saved-jump.json');
  await (await download).saveAs(file);
  expect(cliSim(file).stateHash).toBe(edited);
  const saved = parseMotion(file, readFileSync(file, 'utf8'));
  expect(saved.scene).toBe('aerials-site');

  await page.locator('#btn-clear').click();
  await expect(page.locator('.marker')).toHaveCount(0);
  const cleared = await nextTake(page, edited);
  await page.locator('#import-file').setInputFiles(file);
  await expect(page.locator('.marker')).toHaveCount(motion.events.length);
  expect(await nextTake(page, cleared)).toBe(edited);
  expect((await info(page)).events).toEqual(saved.events);
  await expect(page.locator('#status-message')).toContainText('saved-jump.json');
});

test('a shared jump link reopens in a fresh page to the same state hash as the page and the CLI', async ({ page, browser }) => {
  test.setTimeout(120_000);
  const motion = preset();
  const original = await openMotion(page, motion);
  const i = roomiest(motion.events);
  await page.locator(`.marker[data-index="${i}"]`).click();
  await page.locator(`.marker[data-index="${i}"]`).press('ArrowRight'); // one step later
  const edited = await nextTake(page, original);
  await page.locator('#btn-share').click();
  await expect(page.locator('#share-panel')).toBeVisible();
  const link = await page.locator('#share-link').inputValue();
  expect(link).toContain('#motion=');
  expect(cliSim(link).stateHash).toBe(edited);

  const fresh = await (await browser.newContext()).newPage();
  await fresh.goto(link);
  await fresh.waitForFunction(() => window.__airtime?.ready === true, null, { timeout: 30_000 });
  await expect(fresh.locator('#scene-name')).toHaveText('Aerials site');
  expect(await nextTake(fresh)).toBe(edited);
  expect((await info(fresh)).events).toEqual((await info(page)).events);
  await expect(fresh.locator('#status-message')).toContainText('share link');
  await fresh.context().close();
});
