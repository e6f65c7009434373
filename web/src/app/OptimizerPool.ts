// The timing optimizer's pool of workers (paper section 3.2): one per core (capped), each with its
// own wasm module. A run hands every worker the saved state at the earliest affected step and the
// events, then deals out sample times one at a time as workers become free, so slow samples do not
// hold up the rest. Cancelling terminates the workers (they are respawned for the next run).
import type { Motion, MotionEvent } from '../model/motion';
import type { TrajectoryDoc } from '../exports/trajectory';
import type { ProbeTrack } from '../analysis/probeTrack';
import type { FromPool, ToPool } from '../worker/protocol';

export const MAX_POOL = 8;

export interface PoolJob {
  sceneId: string;
  modelsBase: string;
  events: MotionEvent[];
  eventIndex: number;
  start: { step: number; bytes?: Uint8Array };
  durationSteps: number;
  /** Sample times; `null` entries are skipped (invalid samples). */
  times: (number | null)[];
}

export class CancelledError extends Error {
  override name = 'CancelledError';
}

export function poolSize(): number {
  const n = Number(navigator.hardwareConcurrency) || 2;
  return Math.max(1, Math.min(MAX_POOL, n));
}

export class OptimizerPool {
  private workers: Worker[] = [];
  private runId = 0;
  private cancelRun: (() => void) | null = null;
  /** The physics probe's own worker (spawned when first asked). */
  private probeWorker: Worker | null = null;
  readonly size = poolSize();

  get running(): boolean {
    return this.cancelRun !== null;
  }

  private spawn(): Worker {
    return new Worker(new URL('../worker/optimize.worker.ts', import.meta.url), { type: 'module', name: `airtime-optimize-${this.workers.length}` });
  }

  /** Costs per sample (null: invalid or no entry); onProgress(done, total) after each. */
  run(job: PoolJob, onProgress: (done: number, total: number, index: number, cost: number | null) => void): Promise<(number | null)[]> {
    if (this.cancelRun) throw new Error('an optimization is already running');
    const run = ++this.runId;
    const queue = job.times.map((t, i) => ({ t, i })).filter((s): s is { t: number; i: number } => s.t !== null);
    const total = queue.length;
    const costs: (number | null)[] = job.times.map(() => null);
    const n = Math.max(1, Math.min(this.size, total));
    while (this.workers.length < n) this.workers.push(this.spawn());
    const workers = this.workers.slice(0, n);
    let done = 0;
    return new Promise((resolve, reject) => {
      const listeners: [Worker, (ev: MessageEvent<FromPool>) => void, (ev: ErrorEvent) => void][] = [];
      const finish = () => {
        for (const [w, onMsg, onErr] of listeners) {
          w.removeEventListener('message', onMsg);
          w.removeEventListener('error', onErr);
        }
        this.cancelRun = null;
      };
      const stop = (err: Error) => {
        finish();
        // Busy workers cannot be interrupted mid-sample: replace them.
        for (const w of this.workers) w.terminate();
        this.workers = [];
        reject(err);
      };
      this.cancelRun = () => stop(new CancelledError('optimization cancelled'));
      if (total === 0) {
        finish();
        resolve(costs);
        return;
      }
      const feed = (w: Worker) => {
        const s = queue.shift();
        if (s) w.postMessage({ op: 'sample', run, index: s.i, t: s.t } satisfies ToPool);
      };
      for (const w of workers) {
        const onMsg = (ev: MessageEvent<FromPool>) => {
          const m = ev.data;
          if (m.run !== run) return;
          if (m.op === 'ready') feed(w);
          else if (m.op === 'cost') {
            costs[m.index] = m.cost;
            done++;
            onProgress(done, total, m.index, m.cost);
            if (done === total) {
              finish();
              resolve(costs);
            } else feed(w);
          } else if (m.op === 'error') {
            stop(new Error(`an optimization worker failed: ${m.message}`));
          }
        };
        const onErr = (ev: ErrorEvent) => {
          ev.preventDefault();
          stop(new Error(`an optimization worker failed: ${ev.message || 'it did not start'}`));
        };
        w.addEventListener('message', onMsg);
        w.addEventListener('error', onErr);
        listeners.push([w, onMsg, onErr]);
        const bytes = job.start.bytes?.slice();
        const begin: ToPool = {
          op: 'begin', run, sceneId: job.sceneId, modelsBase: job.modelsBase, events: job.events,
          eventIndex: job.eventIndex, startStep: job.start.step, bytes, durationSteps: job.durationSteps,
        };
        w.postMessage(begin, bytes ? [bytes.buffer] : []);
      }
    });
  }

  cancel(): void {
    this.cancelRun?.();
  }

  /**
   * One job on the first worker, with its run id: `message` is sent, `handle` reads the worker's
   * replies (calling `resolve` with the result) until the job ends. `cancel()` stops it (the busy
   * worker is replaced: it cannot be interrupted).
   */
  private single<R>(message: (run: number) => ToPool, transfer: Transferable[], what: string,
    handle: (m: FromPool, resolve: (r: R) => void) => void): Promise<R> {
    if (this.cancelRun) return Promise.reject(new Error('the pool is busy with an optimization; try again when it has finished'));
    if (this.workers.length === 0) this.workers.push(this.spawn());
    const w = this.workers[0];
    return this.job(w, message, transfer, what, handle, (cancel) => (this.cancelRun = cancel), () => this.replace(w));
  }

  /** `message` on worker `w` with a new run id, its replies to `handle` until it resolves or fails.
   *  `onCancel` receives the job's cancel (single jobs only); `onCrash` replaces a worker that died. */
  private job<R>(w: Worker, message: (run: number) => ToPool, transfer: Transferable[], what: string,
    handle: (m: FromPool, resolve: (r: R) => void) => void, onCancel: ((cancel: (() => void) | null) => void) | null, onCrash: () => void): Promise<R> {
    const run = ++this.runId;
    return new Promise<R>((resolve, reject) => {
      const done = () => {
        w.removeEventListener('message', onMsg);
        w.removeEventListener('error', onErr);
        onCancel?.(null);
      };
      const onMsg = (ev: MessageEvent<FromPool>) => {
        const m = ev.data;
        if (m.run !== run) return;
        if (m.op === 'error') {
          done();
          reject(new Error(`${what} failed: ${m.message}`));
        } else handle(m, (r) => {
          done();
          resolve(r);
        });
      };
      const onErr = (ev: ErrorEvent) => {
        ev.preventDefault();
        done();
        onCrash();
        reject(new Error(`${what} failed: ${ev.message || 'its worker did not start'}`));
      };
      onCancel?.(() => {
        done();
        onCrash();
        reject(new CancelledError(`${what} cancelled`));
      });
      w.addEventListener('message', onMsg);
      w.addEventListener('error', onErr);
      w.postMessage(message(run), transfer);
    });
  }

  /** A busy worker cannot be interrupted: it is terminated and dropped (respawned when next needed). */
  private replace(w: Worker): void {
    w.terminate();
    this.workers = this.workers.filter((o) => o !== w);
  }

  /** "Find me a …" (sports/find.ts): `onBest` with each improvement, then the result (found or the budget spent). */
  find(job: { sceneId: string; modelsBase: string; code: string; starts: Motion[]; budget: number; seed: number },
    onBest: (p: { evaluations: number; seconds: number; value: number; summary: string | null }, motion: Motion) => void,
  ): Promise<{ found: boolean; evaluations: number; seconds: number; summary: string | null; motion: Motion }> {
    return this.single((run) => ({ op: 'find', run, ...job }), [], 'the search', (m, resolve) => {
      if (m.op === 'findBest') onBest(m, m.motion);
      else if (m.op === 'found') resolve(m);
    });
  }

  /** Several events at once by the simplex method (sim/optimizeEvents.ts). */
  optimizeEvents(job: Omit<Extract<ToPool, { op: 'optimizeEvents' }>, 'op' | 'run'>, onProgress: (evaluations: number, best: number | null) => void,
  ): Promise<{ events: MotionEvent[]; cost: number | null; previous: number | null; evaluations: number }> {
    const bytes = job.bytes?.slice();
    return this.single((run) => ({ op: 'optimizeEvents', run, ...job, bytes }), bytes ? [bytes.buffer] : [], 'the optimization', (m, resolve) => {
      if (m.op === 'eventsProgress') onProgress(m.evaluations, m.best);
      else if (m.op === 'eventsDone') resolve(m);
    });
  }

  /** A whole motion simulated with the core's probe on (analysis/probeTrack.ts): the overlays' and the plot's track. */
  probe(sceneId: string, modelsBase: string, motion: Motion): Promise<ProbeTrack> {
    // A worker of its own: the overlays never wait for an optimization, nor hold one up.
    const w = (this.probeWorker ??= this.spawn());
    return this.job(w, (run) => ({ op: 'probe', run, sceneId, modelsBase, motion }), [], 'the physics probe', (m, resolve) => {
      if (m.op === 'probe') resolve(m.track);
    }, null, () => {
      w.terminate();
      this.probeWorker = null;
    });
  }

  /** A whole motion simulated as the CLI's `sim --trajectory` does: its trajectory and final hash (the exports). */
  trajectory(sceneId: string, modelsBase: string, motion: Motion): Promise<{ doc: TrajectoryDoc; stateHash: string }> {
    return this.single((run) => ({ op: 'trajectory', run, sceneId, modelsBase, motion }), [], 'the export', (m, resolve) => {
      if (m.op === 'trajectory') resolve({ doc: m.doc, stateHash: m.stateHash });
    });
  }
}
