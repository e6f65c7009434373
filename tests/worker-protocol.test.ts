// The workers' logic (attachSimWorker, attachOptimizeWorker) driven over real MessageChannels in
// Node, with the real wasm module: the protocol, ping-pong buffers, takes resimulated from saved
// states, live presses, and the determinism contract with the CLI's runMotion. No browser needed,
// so it runs in Vitest; the browser's own worker is covered by the e2e tests.
import { expect, it as test } from 'vitest';
import { readFileSync } from 'node:fs';
import { MessageChannel } from 'node:worker_threads';
import { parseMotion, type Motion } from '../web/src/model/motion';
import { loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { loadModuleNode } from '../web/src/sim/loadModuleNode';
import { runMotion } from '../web/src/sim/runMotion';
import { SimCore } from '../web/src/sim/SimCore';
import type { Endpoint, FromPool, FromWorker, ToPool, ToWorker } from '../web/src/worker/protocol';
import { attachSimWorker } from '../web/src/worker/simWorker';
import { attachOptimizeWorker } from '../web/src/worker/optimizeWorker';
import { evaluateTiming, firstAffectedStep, planTiming } from '../web/src/sim/optimizeTiming';
import { PRESET_DIVE } from './helpers';
import { timingCostOf } from '../web/src/sports';

const PRESET = 'public/models/' + PRESET_DIVE;

class Harness {
  private inbox: FromWorker[] = [];
  private waiters: (() => void)[] = [];
  readonly page;

  constructor() {
    const { port1, port2 } = new MessageChannel();
    attachSimWorker(port2 as unknown as Endpoint, { loadModule: () => loadModuleNode(), reader: () => nodeReader });
    this.page = port1;
    port1.on('message', (m: FromWorker) => {
      this.inbox.push(m);
      this.waiters.splice(0).forEach((w) => w());
    });
  }

  send(msg: ToWorker, transfer: ArrayBuffer[] = []): void {
    this.page.postMessage(msg, transfer);
  }

  /** The next message with this op (earlier other messages are kept in order). */
  async next<K extends FromWorker['op']>(op: K, timeout = 30_000): Promise<Extract<FromWorker, { op: K }>> {
    const deadline = Date.now() + timeout;
    for (;;) {
      const i = this.inbox.findIndex((m) => m.op === op);
      if (i >= 0) return this.inbox.splice(i, 1)[0] as Extract<FromWorker, { op: K }>;
      const err = this.inbox.find((m) => m.op === 'error');
      if (err && op !== 'error') throw new Error(`worker error while waiting for ${op}: ${JSON.stringify(err)}`);
      if (Date.now() > deadline) throw new Error(`no ${op} message in ${timeout} ms`);
      await new Promise<void>((r) => {
        this.waiters.push(r);
        setTimeout(r, 200);
      });
    }
  }

  drain(): FromWorker[] {
    return this.inbox.splice(0);
  }

  /** Steps in page-like chunks until finished, handing every buffer back; returns the finish. */
  async runToEnd(chunk: number): Promise<Extract<FromWorker, { op: 'finished' }>> {
    let spare: Float32Array | undefined;
    for (let i = 0; i < 100_000; i++) {
      if (spare) this.send({ op: 'step', steps: chunk, buffer: spare }, [spare.buffer as ArrayBuffer]);
      else this.send({ op: 'step', steps: chunk });
      const f = await this.next('frame');
      expect(f.cause).toBe('step');
      spare = f.poses;
      if (f.finished) return this.next('finished');
    }
    throw new Error('never finished');
  }

  close(): void {
    this.page.close();
  }
}

const preset = (): Motion => parseMotion(PRESET, readFileSync(PRESET, 'utf8'));

async function reference(motion: Motion): Promise<string> {
  const bundle = await loadSceneBundle(nodeReader, motion.scene);
  return runMotion(new SimCore(await loadModuleNode(), bundle), motion).stateHash;
}

test('load simulates the take at once; ping-pong replay to the end gives the same final hash as runMotion (the CLI)', async () => {
  const motion = preset();
  const h = new Harness();
  h.send({ op: 'load', sceneId: motion.scene, modelsBase: 'unused/', motion, source: PRESET, rev: 3 });
  const ready = await h.next('ready');
  expect(ready.bodyCount).toBe(13);
  expect(ready.events).toEqual(motion.events);
  const take = await h.next('take');
  const expected = await reference(motion);
  expect(take).toMatchObject({ rev: 3, stateHash: expected, blownUp: false, resumedFrom: 0, ghostSteps: 0 });
  expect(take.verdict?.code).toBe('101B');
  expect(take.metrics.submerged).toBeGreaterThan(0);
  const first = await h.next('frame');
  expect(first).toMatchObject({ cause: 'load', time: 0, stepCount: 0, finished: false, replay: true, takeSteps: take.steps });
  expect(first.poses).toHaveLength(13 * 7);
  const done = await h.runToEnd(17);
  expect(done.stateHash).toBe(expected);
  expect(done.stepCount).toBe(take.steps);
  expect(done.verdict?.code).toBe('101B');
  // After the end, steps do nothing but still answer with a frame.
  h.send({ op: 'step', steps: 100 });
  const after = await h.next('frame');
  expect(after.finished).toBe(true);
  expect(after.stepCount).toBe(done.stepCount);
  h.send({ op: 'hash', id: 7 });
  expect(await h.next('hash')).toMatchObject({ id: 7, stateHash: expected });
  // Scrubbing: a seek shows the recorded pose of that step; stepping on from there replays it.
  h.send({ op: 'seek', step: 400 });
  const s = await h.next('frame');
  expect(s).toMatchObject({ cause: 'seek', stepCount: 400, finished: false, replay: true });
  h.send({ op: 'seek', step: 1e9 });
  expect((await h.next('frame')).stepCount).toBe(take.steps);
  h.close();
});

test('live presses while playing cut the take and go on live: acting the preset out gives the CLI\'s hash', async () => {
  const motion = preset();
  const h = new Harness();
  h.send({ op: 'load', sceneId: motion.scene, modelsBase: 'unused/' });
  const ready = await h.next('ready');
  expect(ready.events).toEqual([]);
  const empty = await h.next('take');
  expect(empty.verdict).toBeNull();
  await h.next('frame');
  let step = 0;
  for (const e of motion.events) {
    const target = Math.round(e.t / ready.dt);
    if (target > step) {
      h.send({ op: 'step', steps: target - step });
      const f = await h.next('frame');
      expect(f.stepCount).toBe(target);
      step = target;
    }
    h.send({ op: 'setAction', action: e.action, x: e.x, y: e.y, live: true, rev: 1 });
    const ev = await h.next('events');
    expect(ev.added).toMatchObject({ action: e.action, x: e.x, y: e.y });
    expect(Math.round(ev.added.t / ready.dt)).toBe(target);
    const cut = await h.next('frame');
    expect(cut).toMatchObject({ stepCount: target, takeSteps: target, replay: false });
  }
  const live = await h.runToEnd(50);
  const expected = await reference({ ...motion, duration: undefined });
  expect(live.stateHash).toBe(expected);

  h.send({ op: 'setAction', action: 'pike', x: 0.5, y: 0.5, live: true, rev: 2 });
  expect((await h.next('error')).kind).toBe('protocol'); // the run is over at the end

  h.send({ op: 'seek', step: 0 });
  expect(await h.next('frame')).toMatchObject({ cause: 'seek', time: 0, finished: false });
  expect((await h.runToEnd(33)).stateHash).toBe(expected);
  h.close();
});

test('reset, snapshot and restore: a restored state goes on to the same final hash', async () => {
  const motion = preset();
  const expected = await reference(motion);
  const h = new Harness();
  h.send({ op: 'load', sceneId: motion.scene, modelsBase: 'unused/', motion });
  const ready = await h.next('ready');
  expect((await h.next('take')).stateHash).toBe(expected);
  await h.next('frame');
  // A snapshot mid-flight (between saved states), then reset, then restore it.
  h.send({ op: 'seek', step: 777 });
  await h.next('frame');
  h.send({ op: 'snapshot', id: 3 });
  const snap = await h.next('snapshot');
  expect(snap).toMatchObject({ id: 3, step: 777 });
  expect(snap.time).toBeCloseTo(777 * ready.dt, 9);
  h.send({ op: 'reset' });
  expect(await h.next('frame')).toMatchObject({ cause: 'seek', time: 0 });
  h.send({ op: 'restore', bytes: snap.bytes, rev: 5 }, [snap.bytes.buffer as ArrayBuffer]);
  const restored = await h.next('take');
  expect(restored.rev).toBe(5);
  expect(restored.resumedFrom).toBe(777);
  expect(restored.stateHash).toBe(expected);
  expect(await h.next('frame')).toMatchObject({ cause: 'take' });
  // A snapshot of another scene's size is refused with a message; the take stays.
  h.send({ op: 'restore', bytes: new Uint8Array(12), rev: 6 });
  expect((await h.next('error')).message).toMatch(/snapshot is 12 bytes/);
  h.close();
});

test('setEvents resimulates from the nearest saved state before the first change; a paused press inserts at the playhead', async () => {
  const motion = preset();
  const h = new Harness();
  h.send({ op: 'load', sceneId: motion.scene, modelsBase: 'unused/', motion });
  const ready = await h.next('ready');
  const original = await h.next('take');
  await h.next('frame');
  const edited = motion.events.map((e, i) => (i === 3 ? { ...e, x: 0.9, y: 0.4 } : e));
  h.send({ op: 'setEvents', events: edited, rev: 9 });
  const t1 = await h.next('take');
  expect(t1.rev).toBe(9);
  expect(t1.resumedFrom).toBeGreaterThan(0);
  expect(t1.resumedFrom).toBeLessThanOrEqual(Math.round(edited[3].t / ready.dt));
  expect(t1.stateHash).toBe(await reference({ ...motion, events: edited }));
  expect(t1.stateHash).not.toBe(original.stateHash);
  expect((await h.next('frame')).ghost).toBeUndefined();
  // Back to the original events (an undo): the original hash, bit for bit.
  h.send({ op: 'setEvents', events: motion.events, rev: 10, ghost: true });
  const t2 = await h.next('take');
  expect(t2.stateHash).toBe(original.stateHash);
  expect(t2.ghostSteps).toBe(t1.steps);
  const withGhost = await h.next('frame');
  expect(withGhost.ghost).toHaveLength(13 * 7);

  // Paused at 1.0 s: a press inserts there, after the events already due, and resimulates.
  h.send({ op: 'seek', step: Math.round(1.0 / ready.dt) });
  await h.next('frame');
  h.send({ op: 'setAction', action: 'tuck', x: 0.3, y: 0.6, live: false, rev: 11 });
  const t3 = await h.next('take');
  const at = t3.events.findIndex((e) => e.action === 'tuck');
  expect(t3.events[at]).toEqual({ t: 1, action: 'tuck', x: 0.3, y: 0.6 });
  expect(t3.events[at - 1].t).toBeLessThanOrEqual(1);
  expect(t3.events[at + 1].t).toBeGreaterThan(1);
  expect(t3.stateHash).toBe(await reference({ ...motion, events: t3.events }));

  // The saved state the optimizer starts from.
  h.send({ op: 'stateBefore', id: 4, step: 900 });
  const sb = await h.next('stateBefore');
  expect(sb.id).toBe(4);
  expect(sb.step).toBeLessThanOrEqual(900);
  expect(sb.step).toBeGreaterThan(800);
  expect(sb.bytes!.byteLength).toBeGreaterThan(0);
  h.close();
});

test('an optimization pool worker evaluates samples from the saved state exactly as evaluateTiming does', async () => {
  const motion = preset();
  const h = new Harness();
  h.send({ op: 'load', sceneId: motion.scene, modelsBase: 'unused/', motion });
  const ready = await h.next('ready');
  const take = await h.next('take');
  const plan = planTiming(motion.events, 4, ready.dt, 0.1, 5);
  h.send({ op: 'stateBefore', id: 1, step: firstAffectedStep(plan, motion.events, ready.dt) });
  const start = await h.next('stateBefore');

  const { port1, port2 } = new MessageChannel();
  attachOptimizeWorker(port2 as unknown as Endpoint, { loadModule: () => loadModuleNode(), reader: () => nodeReader });
  const got: FromPool[] = [];
  port1.on('message', (m: FromPool) => got.push(m));
  const send = (m: ToPool) => port1.postMessage(m);
  send({ op: 'begin', run: 1, sceneId: motion.scene, modelsBase: 'unused/', events: motion.events, eventIndex: 4, startStep: start.step, bytes: start.bytes, durationSteps: ready.durationSteps });
  plan.times.forEach((t, index) => send({ op: 'sample', run: 1, index, t }));
  const deadline = Date.now() + 30_000;
  while (got.filter((m) => m.op === 'cost').length < plan.times.length && Date.now() < deadline) await new Promise((r) => setTimeout(r, 20));
  expect(got[0]).toEqual({ op: 'ready', run: 1 });
  const costs = got.filter((m): m is Extract<FromPool, { op: 'cost' }> => m.op === 'cost').sort((a, b) => a.index - b.index).map((m) => m.cost);
  const bundle = await loadSceneBundle(nodeReader, motion.scene);
  const expected = evaluateTiming(new SimCore(await loadModuleNode(), bundle), motion.events, 4, plan.times, { step: 0 }, ready.durationSteps, timingCostOf);
  expect(costs).toEqual(expected);
  // The current time's sample is the take's own entry cost.
  expect(costs[plan.times.indexOf(motion.events[4].t)]).toBe(take.metrics.cost);
  port1.close();
  h.close();
});

test('errors: unknown scene and bad actions name what is wrong; bad events are refused', async () => {
  const h = new Harness();
  h.send({ op: 'step', steps: 10 });
  expect(await h.next('error')).toMatchObject({ kind: 'protocol', fatal: false });
  h.send({ op: 'load', sceneId: 'no-such-scene', modelsBase: 'unused/' });
  const e1 = await h.next('error');
  expect(e1.kind).toBe('model');
  expect(e1.message).toContain('no-such-scene');
  const motion = preset();
  const bad = { ...motion, events: [{ t: 0, action: 'cannonball', x: 0.5, y: 0.5 }] };
  h.send({ op: 'load', sceneId: motion.scene, modelsBase: 'unused/', motion: bad, source: 'bad.json' });
  const e2 = await h.next('error');
  expect(e2.kind).toBe('model');
  expect(e2.message).toContain('bad.json');
  expect(e2.message).toContain('events[0].action');
  h.send({ op: 'load', sceneId: motion.scene, modelsBase: 'unused/' });
  await h.next('ready');
  h.send({ op: 'setAction', action: 'cannonball', x: 0.5, y: 0.5, live: false, rev: 1 });
  expect((await h.next('error')).message).toContain('cannonball');
  h.send({ op: 'setEvents', events: [{ t: 1, action: 'pike', x: 0.5, y: 0.5 }, { t: 0.5, action: 'tuck', x: 0.5, y: 0.5 }], rev: 2 });
  const e3 = await h.next('error');
  expect(e3).toMatchObject({ kind: 'protocol', op2: 'setEvents' });
  expect(e3.message).toContain('time order');
  h.close();
});

test('a ride: a new take starts with the start action, the sticks drive it live, the HUD reads it, and riding again from the top keeps the best run (not the longest) as the ghost to race', async () => {
  const h = new Harness();
  h.send({ op: 'load', sceneId: 'ride-flags', modelsBase: 'unused/' });
  const ready = await h.next('ready');
  expect(ready.events).toEqual([{ t: 0, action: 'crouch', x: 0.5, y: 0.5 }]);
  const take = await h.next('take');
  expect(take.complete).toBe(false);
  expect(take.steps).toBe(0);
  await h.next('frame');
  // Two seconds of leaning a little on the heels, a frame (8 steps) at a time.
  const drive = async (steps: number, lean: number) => {
    let f: Extract<FromWorker, { op: 'frame' }> | undefined;
    for (let k = 0; k < steps; k += 8) {
      h.send({ op: 'step', steps: 8, controls: new Float64Array([lean, 0, 0, 0]) });
      f = await h.next('frame');
    }
    return f!;
  };
  const first = await drive(1000, -0.2);
  expect(first.takeSteps).toBe(1000);
  expect(first.hud?.map((i) => i.label)).toEqual(expect.arrayContaining(['speed', 'gates', 'time']));
  expect(first.stabilizer).toBeDefined();
  h.send({ op: 'controls' });
  const controls = await h.next('controls');
  expect(controls.controls.lean).toEqual([0, -20]);
  expect(first.hud?.map((i) => i.label)).not.toContain('fallen');
  // Back to the top and ride again: the first run (1000 steps) is the ghost now. This run leans
  // hard over the toe edge and falls in about a second, but rides on longer (1600 steps).
  h.send({ op: 'seek', step: 0 });
  await h.next('frame');
  const again = await drive(1600, 1);
  expect(again.ghostSteps).toBe(1000);
  expect(again.ghost).toBeDefined();
  expect(again.takeSteps).toBe(1600);
  expect(again.hud?.map((i) => i.label)).toContain('fallen');
  // From the top once more: the ghost is still the best run (farther before a fall), not the longest.
  h.send({ op: 'seek', step: 0 });
  await h.next('frame');
  const third = await drive(80, 0);
  expect(third.ghostSteps).toBe(1000);
  expect(third.takeSteps).toBe(80);
  h.close();
});
