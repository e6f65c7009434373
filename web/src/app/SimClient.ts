// The page's handle on the simulation worker: typed sends, one listener, request/reply promises for
// saved states and hashes, and the ping-pong pose buffers (the last two frames, for interpolation,
// and the ghost's).
import type { Motion, MotionEvent } from '../model/motion';
import type { FrameMsg, FromWorker, ToWorker } from '../worker/protocol';

export interface SimClientHandlers {
  onMessage(msg: FromWorker): void;
  /** The worker script itself failed (did not load, threw at top level). */
  onWorkerError(message: string): void;
}

export class SimClient {
  private worker: Worker;
  private nextId = 1;
  private pending = new Map<number, (msg: FromWorker) => void>();
  /** Pose buffers the page is done with, returned to the worker with the next step. */
  private spare: Float32Array[] = [];
  private spareGhost: Float32Array[] = [];
  /** A step request is in flight (one at a time). */
  inFlight = false;

  constructor(private readonly handlers: SimClientHandlers) {
    this.worker = this.spawn();
  }

  private spawn(): Worker {
    const w = new Worker(new URL('../worker/sim.worker.ts', import.meta.url), { type: 'module', name: 'airtime-sim' });
    w.addEventListener('message', (ev: MessageEvent<FromWorker>) => this.receive(ev.data));
    w.addEventListener('error', (ev) => {
      ev.preventDefault();
      this.inFlight = false;
      this.handlers.onWorkerError(ev.message || 'the simulation worker failed to start');
    });
    w.addEventListener('messageerror', () => this.handlers.onWorkerError('a message from the simulation worker could not be read'));
    return w;
  }

  /** Replaces a dead worker with a fresh one (after a wasm abort). */
  restart(): void {
    this.worker.terminate();
    this.pending.clear();
    this.spare.length = 0;
    this.spareGhost.length = 0;
    this.inFlight = false;
    this.worker = this.spawn();
  }

  private receive(msg: FromWorker): void {
    if (msg.op === 'frame' && msg.cause === 'step') this.inFlight = false;
    if (msg.op === 'error' && (msg.op2 === 'step' || msg.op2 === undefined)) this.inFlight = false;
    if ((msg.op === 'stateBefore' || msg.op === 'hash') && this.pending.has(msg.id)) {
      const resolve = this.pending.get(msg.id)!;
      this.pending.delete(msg.id);
      resolve(msg);
    }
    this.handlers.onMessage(msg);
  }

  private send(msg: ToWorker, transfer: Transferable[] = []): void {
    this.worker.postMessage(msg, transfer);
  }

  load(sceneId: string, modelsBase: string, motion: Motion | undefined, source: string | undefined, rev: number): void {
    this.inFlight = false;
    this.send({ op: 'load', sceneId, modelsBase, motion, source, rev });
  }

  /** Gives a pose buffer the page no longer reads back to the worker's pool. */
  recycle(buffer: Float32Array): void {
    if (this.spare.length < 2) this.spare.push(buffer);
  }

  recycleGhost(buffer: Float32Array): void {
    if (this.spareGhost.length < 2) this.spareGhost.push(buffer);
  }

  /** Moves the playhead; `controls` (the channels' values) drives the take live from the playhead. */
  step(steps: number, controls?: Float64Array): void {
    const buffer = this.spare.pop();
    const ghostBuffer = this.spareGhost.pop();
    const transfer: Transferable[] = [];
    if (buffer) transfer.push(buffer.buffer);
    if (ghostBuffer) transfer.push(ghostBuffer.buffer);
    this.inFlight = true;
    this.send({ op: 'step', steps, buffer, ghostBuffer, controls }, transfer);
  }

  /** Asks for the take's control track (the answer updates the page's copy, for Save and Share). */
  requestControls(): void {
    this.send({ op: 'controls' });
  }

  seek(step: number): void {
    this.send({ op: 'seek', step });
  }

  setEvents(events: MotionEvent[], rev: number, ghost = false): void {
    this.send({ op: 'setEvents', events, rev, ghost });
  }

  /** A palette press; `step`, for live presses, is the step of the frame on screen. */
  press(action: string, x: number, y: number, live: boolean, rev: number, step?: number): void {
    this.send({ op: 'setAction', action, x, y, live, rev, step });
  }

  retime(events: MotionEvent[]): void {
    this.send({ op: 'retime', events });
  }

  stateBefore(step: number): Promise<{ step: number; bytes?: Uint8Array }> {
    const id = this.nextId++;
    return new Promise((resolve) => {
      this.pending.set(id, (m) => m.op === 'stateBefore' && resolve({ step: m.step, bytes: m.bytes }));
      this.send({ op: 'stateBefore', id, step });
    });
  }

  hash(): Promise<{ stateHash: string; time: number; stepCount: number }> {
    const id = this.nextId++;
    return new Promise((resolve) => {
      this.pending.set(id, (m) => m.op === 'hash' && resolve(m));
      this.send({ op: 'hash', id });
    });
  }
}

export type { FrameMsg };
