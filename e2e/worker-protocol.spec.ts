// The worker's logic (attachSimWorker) driven over a real MessageChannel in Node, with the real
// wasm module: the protocol, ping-pong buffers, snapshots and the determinism contract with the CLI's
// runMotion. No browser needed.
import { expect, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { MessageChannel } from 'node:worker_threads';
import { parseMotion, type Motion } from '../web/src/model/motion';
import { loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { loadModuleNode } from '../web/src/sim/loadModuleNode';
import { runMotion } from '../web/src/sim/runMotion';
import { SimCore } from '../web/src/sim/SimCore';
import type { Endpoint, FromWorker, ToWorker } from '../web/src/worker/protocol';
import { attachSimWorker } from '../web/src/worker/simWorker';
import { PRESET } from './helpers';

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

test('load, ping-pong steps to the end: same final hash as runMotion (the CLI)', async () => {
  const motion = preset();
  const h = new Harness();
  h.send({ op: 'load', sceneId: motion.scene, modelsBase: 'unused/', motion, source: PRESET });
  const ready = await h.next('ready');
  expect(ready.bodyCount).toBe(13);
  expect(ready.events).toEqual(motion.events);
  const first = await h.next('frame');
  expect(first.cause).toBe('load');
  expect(first.time).toBe(0);
  expect(first.poses).toHaveLength(13 * 7);
  expect(first.metrics).toBeDefined();
  const done = await h.runToEnd(17);
  expect(done.stateHash).toBe(await reference(motion));
  // After the end, steps do nothing but still answer with a frame.
  h.send({ op: 'step', steps: 100 });
  const after = await h.next('frame');
  expect(after.finished).toBe(true);
  expect(after.stepCount).toBe(done.stepCount);
  h.send({ op: 'hash', id: 7 });
  const hash = await h.next('hash');
  expect(hash).toMatchObject({ id: 7, stateHash: done.stateHash });
  h.close();
});

test('setAction records at the current time; reset replays the take; clearEvents empties it', async () => {
  const motion = preset();
  const h = new Harness();
  h.send({ op: 'load', sceneId: motion.scene, modelsBase: 'unused/' });
  const ready = await h.next('ready');
  expect(ready.events).toEqual([]);
  await h.next('frame');
  // Act the preset out online, pressing each event at its step.
  let step = 0;
  for (const e of motion.events) {
    const target = Math.round(e.t / ready.dt);
    if (target > step) {
      h.send({ op: 'step', steps: target - step });
      const f = await h.next('frame');
      expect(f.stepCount).toBe(target);
      step = target;
    }
    h.send({ op: 'setAction', action: e.action, x: e.x, y: e.y });
    const ev = await h.next('events');
    expect(ev.added).toMatchObject({ action: e.action, x: e.x, y: e.y });
    expect(Math.round(ev.added!.t / ready.dt)).toBe(target);
  }
  const live = await h.runToEnd(50);
  const expected = await reference({ ...motion, duration: undefined });
  expect(live.stateHash).toBe(expected);

  h.send({ op: 'setAction', action: 'pike', x: 0.5, y: 0.5 });
  expect((await h.next('error')).kind).toBe('protocol'); // the run is over

  h.send({ op: 'reset' });
  const r = await h.next('frame');
  expect(r).toMatchObject({ cause: 'reset', time: 0, finished: false });
  expect((await h.runToEnd(33)).stateHash).toBe(expected);

  h.send({ op: 'clearEvents' });
  expect((await h.next('events')).events).toEqual([]);
  h.close();
});

test('snapshot and restore: the rest of the run is the same to the bit', async () => {
  const motion = preset();
  const h = new Harness();
  h.send({ op: 'load', sceneId: motion.scene, modelsBase: 'unused/', motion });
  const ready = await h.next('ready');
  await h.next('frame');
  const mid = Math.round(1.3 / ready.dt);
  h.send({ op: 'step', steps: mid });
  expect((await h.next('frame')).stepCount).toBe(mid);
  h.send({ op: 'snapshot', id: 1 });
  const snap = await h.next('snapshot');
  expect(snap.id).toBe(1);
  expect(snap.stepCount).toBe(mid);
  expect(snap.bytes.byteLength).toBeGreaterThan(0);
  const bytes = snap.bytes.slice();
  const end = await h.runToEnd(40);
  h.send({ op: 'restore', bytes }, [bytes.buffer]);
  const back = await h.next('frame');
  expect(back).toMatchObject({ cause: 'restore', stepCount: mid, finished: false });
  expect((await h.runToEnd(9)).stateHash).toBe(end.stateHash);
  h.close();
});

test('editEvent: changing an applied event goes back to t = 0 and resimulates the edited take', async () => {
  const motion = preset();
  const h = new Harness();
  h.send({ op: 'load', sceneId: motion.scene, modelsBase: 'unused/', motion });
  const ready = await h.next('ready');
  await h.next('frame');
  // Not yet applied (the event is in the future): edited in place, no rewind.
  const last = motion.events.length - 1;
  h.send({ op: 'editEvent', index: last, x: 0.2, y: 0.9 });
  const e1 = await h.next('events');
  expect(e1).toMatchObject({ edited: last, rewound: false });
  expect(e1.events[last]).toMatchObject({ x: 0.2, y: 0.9, t: motion.events[last].t });
  // Applied already: back to 0.
  h.send({ op: 'step', steps: Math.round(motion.events[1].t / ready.dt) + 5 });
  await h.next('frame');
  h.send({ op: 'editEvent', index: 1, x: 0.45, y: 0.55 });
  const e2 = await h.next('events');
  expect(e2).toMatchObject({ edited: 1, rewound: true });
  expect(await h.next('frame')).toMatchObject({ cause: 'reset', time: 0 });
  const edited = { ...motion, events: e2.events };
  expect(e2.events[1]).toMatchObject({ x: 0.45, y: 0.55 });
  expect((await h.runToEnd(25)).stateHash).toBe(await reference(edited));
  h.send({ op: 'editEvent', index: 99, x: 0, y: 0 });
  expect((await h.next('error')).kind).toBe('protocol');
  h.close();
});

test('errors: unknown scene and bad actions name what is wrong; a bad snapshot is refused', async () => {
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
  h.send({ op: 'setAction', action: 'cannonball', x: 0.5, y: 0.5 });
  expect((await h.next('error')).message).toContain('cannonball');
  h.send({ op: 'restore', bytes: new Uint8Array(10) });
  expect((await h.next('error')).kind).toBe('sim');
  h.close();
});
