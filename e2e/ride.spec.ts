// The gamepad ride in the page: a stubbed navigator.getGamepads (installed before the app loads, as
// the W3C Gamepad API's own test advice says: a plain object, no GamepadEvent) drives a run on the
// flags terrain, steered by a scripted player from where it sees the rider, through its first
// gates; the HUD counts them. The run is shared by link, reopened, and replays to the same hash;
// the keyboard moves the rider too.
import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { cliSim, openApp } from './helpers';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const GATES = (JSON.parse(readFileSync('public/models/scenes/ride-flags.json', 'utf8')) as { course: { gates: { left: number[]; right: number[] }[] } }).course.gates;

async function installPad(page: Page) {
  await page.addInitScript(() => {
    const buttons = Array.from({ length: 17 }, () => ({ pressed: false, touched: false, value: 0 }));
    const pad = { id: 'Scripted pad (STANDARD GAMEPAD)', index: 0, connected: true, mapping: 'standard', timestamp: 0, axes: [0, 0, 0, 0], buttons };
    (window as unknown as { __pad: typeof pad }).__pad = pad;
    navigator.getGamepads = (() => ({ 0: pad, length: 1 })) as unknown as typeof navigator.getGamepads;
  });
}

const setAxes = (page: Page, axes: number[]) => page.evaluate((a) => {
  const pad = (window as unknown as { __pad: { axes: number[]; timestamp: number } }).__pad;
  pad.axes = a;
  pad.timestamp = performance.now();
}, axes);

const hud = (page: Page) => page.evaluate(() => {
  const out: Record<string, string> = {};
  const dts = [...document.querySelectorAll('#ride-hud dt')];
  for (const dt of dts) out[dt.textContent ?? ''] = dt.nextElementSibling?.textContent ?? '';
  return out;
});

test('a scripted gamepad rides the flags through its first gates, the HUD counts them, and the shared run replays to the same hash', async ({ page, context }) => {
  test.setTimeout(240_000);
  await installPad(page);
  await openApp(page);
  await page.locator('#scene-select').selectOption('ride-flags');
  await expect(page.locator('#scene-name')).toHaveText('Ride: flags');
  await expect(page.locator('.pbutton')).toHaveCount(5);
  await page.waitForFunction(() => window.__airtime!.ready);
  await page.locator('#btn-play').click();
  // The player, in the page (each animation frame, as a person's thumb): it steers toward the next
  // gate's middle as scripts/recordRide.ts's player does, from where it sees the rider, and puts
  // the stick through the pad's radial dead zone (inverted: magnitude 0.15..0.95 reads 0..1).
  await page.evaluate((gates) => {
    const pad = (window as unknown as { __pad: { axes: number[]; timestamp: number } }).__pad;
    let last: number[] | null = null, lastT = 0, vx = 0, vz = 0;
    const frame = () => {
      const a = window.__airtime!;
      const t = a.time, p = a.bodyPosition('pelvis');
      if (p && last && t > lastT + 0.01) {
        vx = (p[0] - last[0]) / (t - lastT);
        vz = (p[2] - last[2]) / (t - lastT);
      }
      if (p && (!last || t > lastT + 0.01)) { last = p; lastT = t; }
      if (p) {
        const g = gates.find((gate) => gate.left[2] > p[2] + 4);
        const aim = g ? (g.left[0] + g.right[0]) / 2 : 0;
        const want = Math.atan2(aim - p[0], 19), have = Math.atan2(vx, Math.max(1, vz));
        const u = Math.max(-1, Math.min(1, -3 * (want - have)));
        const lean = t < 1.5 ? 0 : u > 0.02 ? Math.min(1, 0.6 + 0.4 * u) : 0.5 * u;
        pad.axes = [lean === 0 ? 0 : Math.sign(lean) * (0.15 + 0.8 * Math.abs(lean)), 0, 0, 0];
        pad.timestamp = performance.now();
      }
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }, GATES);
  await expect.poll(async () => {
    const h = await hud(page);
    const [passed, missed] = (h.gates ?? '0/0').split(' ')[0].split('/').map(Number);
    return passed + missed;
  }, { timeout: 120_000, intervals: [500] }).toBeGreaterThanOrEqual(2);
  const h = await hud(page);
  // The HUD counts the gates as the rider goes through them: "passed/missed of 16".
  const [passed, missed] = h.gates.split(' ')[0].split('/').map(Number);
  expect(passed, JSON.stringify(h)).toBe(2);
  expect(missed, JSON.stringify(h)).toBe(0);
  expect(h.gates).toMatch(/of 16$/);
  expect(h.speed).toMatch(/km\/h/);
  // Pause: the take's recorded controls come back for Save and Share; the link replays them.
  await page.locator('#btn-play').click();
  await expect.poll(() => page.evaluate(() => window.__airtime!.playing)).toBe(false);
  await page.waitForTimeout(300);
  // The recorded sticks are drawn on the timeline, under the events: the lean the player steered with.
  const leanLine = page.locator('.timeline-controls .control-line[data-channel="lean"]');
  await expect(leanLine).toHaveCount(1);
  expect(Number(await leanLine.getAttribute('data-changes'))).toBeGreaterThan(20);
  const ys = ((await leanLine.getAttribute('points')) ?? '').split(' ').map((p) => Number(p.split(',')[1]));
  expect(Math.max(...ys) - Math.min(...ys), 'the lean line moves').toBeGreaterThan(5);
  await page.locator('#btn-share').click();
  const link = await page.locator('#share-link').inputValue();
  expect(link).toContain('#motion=');
  // The link replays the ride: a fresh page plays it to its end, to the CLI's hash of the same file.
  const other = await context.newPage();
  await other.goto(link);
  await other.waitForFunction(() => window.__airtime?.ready === true, null, { timeout: 30_000 });
  await expect(other.locator('.timeline-controls .control-line[data-channel="lean"]')).toHaveCount(1);
  await other.locator('#btn-play').click();
  await expect.poll(() => other.evaluate(() => window.__airtime!.finishedHash), { timeout: 120_000 }).not.toBeNull();
  const replayed = await other.evaluate(() => window.__airtime!.finishedHash);
  const motion = await other.evaluate(async () => {
    const a = window.__airtime!;
    return { events: a.events };
  });
  expect(motion.events[0].action).toBe('crouch');
  // The same motion through the CLI: saved from the first page's Save.
  const download = page.waitForEvent('download');
  await page.locator('#btn-export').click();
  const file = join(mkdtempSync(join(tmpdir(), 'airtime-ride-')), 'ride.json');
  await (await download).saveAs(file);
  const saved = JSON.parse(readFileSync(file, 'utf8'));
  expect(Object.keys(saved.controls ?? {})).toContain('lean');
  // A ride lasts as long as it was ridden: the file says so, and the CLI runs it that long.
  expect(saved.duration).toBeGreaterThan(5);
  expect(replayed).toBe(cliSim(file).stateHash);
});

test('the keyboard moves the rider: A held leans to the heels and turns the board', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  await page.locator('#scene-select').selectOption('ride-flags');
  await expect(page.locator('#scene-name')).toHaveText('Ride: flags');
  await page.waitForFunction(() => window.__airtime!.ready);
  // A ride's run is its recorded sticks: the timing optimizer (palette events only) is not offered.
  await expect(page.locator('#optimize-section')).toBeHidden();
  await page.locator('#btn-play').click();
  await expect.poll(() => page.evaluate(() => window.__airtime!.time), { timeout: 20_000 }).toBeGreaterThan(6);
  const before = (await page.evaluate(() => window.__airtime!.bodyPosition('pelvis')))!;
  // The Edge overlay while driving: the worker's reading at the live edge.
  await page.locator('#overlay-bar [data-overlay="edge"]').click();
  await page.locator('#viewport').click({ position: { x: 5, y: 5 } });
  await page.keyboard.down('KeyA');
  await page.waitForTimeout(2500);
  // Carving on the heel edge: the board is well off flat.
  await expect.poll(async () => Math.abs(Number(/^edge (-?\d+)°$/.exec((await page.locator('#overlay-readout').textContent()) ?? '')?.[1] ?? 0))).toBeGreaterThan(5);
  await page.keyboard.up('KeyA');
  const after = (await page.evaluate(() => window.__airtime!.bodyPosition('pelvis')))!;
  // Heels (A) turn a regular rider toward +x: the rider moved well off the line it was on.
  expect(after[0] - before[0]).toBeGreaterThan(2);
  expect(await page.evaluate(() => window.__airtime!.lastError)).toBeNull();
});
