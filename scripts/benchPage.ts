// The page's own benchmark (issue 13, item 4): what a user waits for and what the main thread does,
// measured in the real production build in Chromium, reported, never asserted (a timed test would
// be a flaky test; this is the measuring tool). One JSON object on stdout:
// - coldLoadFirstFrameMs: navigation to the first drawn 3D frame, each load in a fresh browser
//   context (no cache, no service worker);
// - playing: the preset 101B played again from its start in real time, once with the overlays off
//   and once with all of them on, with a Chromium trace of the play. Per drawn frame:
//   animationFrameMs, the page's requestAnimationFrame callbacks (performance.now() around each,
//   summed per frame); mainThreadMs, every task of the page's main thread (worker messages, timers,
//   layout, the callbacks) less its waits for the GPU process; gpuWaitMs, those waits.
// Here Chromium draws WebGL with SwiftShader on the CPU and composites in software, so each frame's
// commit reads the canvas back and waits for SwiftShader to finish drawing it (gpuWaitMs): that
// is the machine's missing GPU, not the page's main thread, and it sets the frame rate here.
// Usage: npm run bench:page (it builds first) [-- --loads n].
import { spawn } from 'node:child_process';
import { parseArgs } from 'node:util';
import { chromium, type Page } from '@playwright/test';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from '../e2e/chromium';

const { values } = parseArgs({ options: { loads: { type: 'string', default: '5' }, port: { type: 'string', default: '4179' } } });
const loads = Number(values.loads);
const base = `http://127.0.0.1:${values.port}/`;

// The built app, served as `vite preview` serves it to the e2e tests.
const server = spawn(process.execPath, ['node_modules/vite/bin/vite.js', 'preview', '--port', values.port!, '--strictPort'], { stdio: ['ignore', 'pipe', 'inherit'] });
await new Promise<void>((resolve, reject) => {
  server.stdout!.on('data', (d: Buffer) => d.toString().includes(String(values.port)) && resolve());
  server.on('exit', (code) => reject(new Error(`vite preview exited (${code})`)));
});

const stats = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  const at = (q: number) => s[Math.min(s.length - 1, Math.floor(q * s.length))];
  const r = (x: number) => Math.round(x * 100) / 100;
  return { n: s.length, min: r(s[0]), median: r(at(0.5)), p95: r(at(0.95)), max: r(s[s.length - 1]) };
};

/** Wraps requestAnimationFrame before the page's scripts run: each frame's callbacks, timed. */
function frameTimer() {
  const w = window as unknown as { __frameWork: Map<number, number>; __recording: boolean };
  w.__frameWork = new Map();
  w.__recording = false;
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) => raf((ts) => {
    const t0 = performance.now();
    try { cb(ts); } finally {
      if (w.__recording) w.__frameWork.set(ts, (w.__frameWork.get(ts) ?? 0) + performance.now() - t0);
    }
  });
}

/** The page's main thread in a Chromium trace: its tasks' time, and the part spent waiting for the
 *  GPU process (the command buffer's Finish), ms. */
function mainThread(buffer: Buffer): { tasks: number; gpuWait: number } {
  type TraceEvent = { name: string; ph: string; dur?: number; pid: number; tid: number; args?: { name?: string } };
  const events = (JSON.parse(buffer.toString()) as { traceEvents: TraceEvent[] }).traceEvents;
  const main = events.find((e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
  let tasks = 0, gpuWait = 0;
  for (const e of events) {
    if (!main || e.pid !== main.pid || e.tid !== main.tid || e.ph !== 'X' || !e.dur) continue;
    if (e.name === 'ThreadControllerImpl::RunTask') tasks += e.dur / 1000;
    else if (e.name === 'CommandBufferHelper::Finish') gpuWait += e.dur / 1000;
  }
  return { tasks, gpuWait };
}

const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
try {
  const firstFrame: number[] = [];
  for (let i = 0; i < loads; i++) {
    const context = await browser.newContext({ viewport: { width: 1440, height: 860 }, serviceWorkers: 'block' });
    const page = await context.newPage();
    await page.goto(base);
    await page.waitForFunction(() => (window.__airtime?.framesRendered ?? 0) >= 1, null, { timeout: 60_000, polling: 'raf' });
    firstFrame.push(await page.evaluate(() => performance.now()));
    await context.close();
  }

  const context = await browser.newContext({ viewport: { width: 1440, height: 860 }, serviceWorkers: 'block' });
  await context.addInitScript(frameTimer);
  const page = await context.newPage();
  await page.goto(base);
  await page.waitForFunction(() => window.__airtime?.ready === true && window.__airtime.framesRendered >= 1, null, { timeout: 60_000 });

  // 101B chosen once (the page simulates and plays it), then each measured play is the finished
  // take played again from its start (Home, then Space), as a user watches a take.
  const select = page.locator('#motion-select');
  const options = await select.locator('option').allTextContents();
  await select.selectOption({ label: options.find((o) => o.includes('101B'))! });
  await page.waitForFunction(() => window.__airtime!.finishedHash !== null && !window.__airtime!.playing, null, { timeout: 120_000 });
  const play = async (p: Page, label: string) => {
    await p.locator('canvas').first().click({ position: { x: 5, y: 5 } });
    await p.keyboard.press('Home');
    const frames0 = await p.evaluate(() => window.__airtime!.framesRendered);
    await browser.startTracing(p, { categories: ['toplevel', 'gpu'] });
    await p.evaluate(() => { const w = window as unknown as { __frameWork: Map<number, number>; __recording: boolean }; w.__frameWork.clear(); w.__recording = true; });
    await p.keyboard.press('Space');
    await p.waitForFunction(() => window.__airtime!.playing, null, { timeout: 10_000 });
    await p.waitForFunction(() => !window.__airtime!.playing, null, { timeout: 60_000 });
    const work = await p.evaluate(() => { const w = window as unknown as { __frameWork: Map<number, number>; __recording: boolean }; w.__recording = false; return [...w.__frameWork.values()]; });
    const frames = Math.max(1, (await p.evaluate(() => window.__airtime!.framesRendered)) - frames0);
    const { tasks, gpuWait } = mainThread(await browser.stopTracing());
    const perFrame = (ms: number) => Math.round((ms / frames) * 100) / 100;
    return { label, framesDrawn: frames, animationFrameMs: stats(work), mainThreadMs: perFrame(tasks - gpuWait), gpuWaitMs: perFrame(gpuWait) };
  };

  const off = await play(page, 'overlays off');
  const keys = await page.locator('#overlay-bar [data-overlay]').evaluateAll((els) => els.map((e) => e.getAttribute('data-overlay')!));
  for (const k of keys) await page.locator(`#overlay-bar [data-overlay="${k}"]`).click();
  const on = await play(page, `overlays on (${keys.join(', ')})`);
  process.stdout.write(JSON.stringify({ benchmark: 'the page, production build, Chromium with SwiftShader WebGL', coldLoadFirstFrameMs: stats(firstFrame), playing: [off, on] }, null, 1) + '\n');
} finally {
  await browser.close();
  server.kill();
}
