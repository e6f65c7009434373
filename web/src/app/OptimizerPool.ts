// The timing optimizer's pool of workers (paper section 3.2): one per core (capped), each with its
// own wasm module. A run hands every worker the saved state at the earliest affected step and the
// events, then deals out sample times one at a time as workers become free, so slow samples do not
// hold up the rest. Cancelling terminates the workers (they are respawned for the next run).
import type { Motion, MotionEvent } from '../model/motion';
import type { TrajectoryDoc } from '../exports/trajectory';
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
   * "Find me a …" on the first worker: `onBest` with each improvement, the result at the end
   * (found or the budget spent). `cancelFind()` stops it (the worker is replaced).
   */
  find(job: { sceneId: string; modelsBase: string; code: string; start: Motion; budget: number; seed: number },
    onBest: (p: { evaluations: number; seconds: number; value: number; summary: string | null }, motion: Motion) => void,
  ): Promise<{ found: boolean; evaluations: number; seconds: number; summary: string | null; motion: Motion }> {
    if (this.cancelRun) return Promise.reject(new Error('the pool is optimizing; search when it has finished'));
    if (this.workers.length === 0) this.workers.push(this.spawn());
    const w = this.workers[0];
    const run = ++this.runId;
    return new Promise((resolve, reject) => {
      const done = () => {
        w.removeEventListener('message', onMsg);
        w.removeEventListener('error', onErr);
        this.cancelRun = null;
      };
      const onMsg = (ev: MessageEvent<FromPool>) => {
        const m = ev.data;
        if (m.run !== run) return;
        if (m.op === 'findBest') onBest(m, m.motion);
        else if (m.op === 'found') {
          done();
          resolve(m);
        } else if (m.op === 'error') {
          done();
          reject(new Error(`the search failed: ${m.message}`));
        }
      };
      const onErr = (ev: ErrorEvent) => {
        ev.preventDefault();
        done();
        this.replace(w);
        reject(new Error(`the search's worker failed: ${ev.message || 'it did not start'}`));
      };
      this.cancelRun = () => {
        done();
        this.replace(w);
        reject(new CancelledError('search cancelled'));
      };
      w.addEventListener('message', onMsg);
      w.addEventListener('error', onErr);
      w.postMessage({ op: 'find', run, ...job } satisfies ToPool);
    });
  }

  /** Several events at once on the first worker (Nelder-Mead); `cancel()` stops it. */
  optimizeEvents(job: Omit<Extract<ToPool, { op: 'optimizeEvents' }>, 'op' | 'run'>, onProgress: (evaluations: number, best: number | null) => void,
  ): Promise<{ events: MotionEvent[]; cost: number | null; previous: number | null; evaluations: number }> {
    if (this.cancelRun) return Promise.reject(new Error('an optimization is already running'));
    if (this.workers.length === 0) this.workers.push(this.spawn());
    const w = this.workers[0];
    const run = ++this.runId;
    return new Promise((resolve, reject) => {
      const done = () => {
        w.removeEventListener('message', onMsg);
        w.removeEventListener('error', onErr);
        this.cancelRun = null;
      };
      const onMsg = (ev: MessageEvent<FromPool>) => {
        const m = ev.data;
        if (m.run !== run) return;
        if (m.op === 'eventsProgress') onProgress(m.evaluations, m.best);
        else if (m.op === 'eventsDone') {
          done();
          resolve(m);
        } else if (m.op === 'error') {
          done();
          reject(new Error(`an optimization worker failed: ${m.message}`));
        }
      };
      const onErr = (ev: ErrorEvent) => {
        ev.preventDefault();
        done();
        this.replace(w);
        reject(new Error(`an optimization worker failed: ${ev.message || 'it did not start'}`));
      };
      this.cancelRun = () => {
        done();
        this.replace(w);
        reject(new CancelledError('optimization cancelled'));
      };
      w.addEventListener('message', onMsg);
      w.addEventListener('error', onErr);
      const bytes = job.bytes?.slice();
      w.postMessage({ op: 'optimizeEvents', run, ...job, bytes } satisfies ToPool, bytes ? [bytes.buffer] : []);
    });
  }

  /** A busy worker cannot be interrupted: it is terminated and dropped (respawned when next needed). */
  private replace(w: Worker): void {
    w.terminate();
    this.workers = this.workers.filter((o) => o !== w);
  }

  /**
   * A whole motion simulated on the first worker, as the CLI's `sim --trajectory` does: its
   * trajectory document and final hash (the exports). Refused while an optimization runs.
   */
  trajectory(sceneId: string, modelsBase: string, motion: Motion): Promise<{ doc: TrajectoryDoc; stateHash: string }> {
    if (this.cancelRun) return Promise.reject(new Error('the pool is optimizing; export when it has finished'));
    if (this.workers.length === 0) this.workers.push(this.spawn());
    const w = this.workers[0];
    const run = ++this.runId;
    return new Promise((resolve, reject) => {
      const done = () => {
        w.removeEventListener('message', onMsg);
        w.removeEventListener('error', onErr);
      };
      const onMsg = (ev: MessageEvent<FromPool>) => {
        const m = ev.data;
        if (m.run !== run) return;
        done();
        if (m.op === 'trajectory') resolve({ doc: m.doc, stateHash: m.stateHash });
        else if (m.op === 'error') reject(new Error(`the export worker failed: ${m.message}`));
      };
      const onErr = (ev: ErrorEvent) => {
        ev.preventDefault();
        done();
        this.replace(w);
        reject(new Error(`the export worker failed: ${ev.message || 'it did not start'}`));
      };
      w.addEventListener('message', onMsg);
      w.addEventListener('error', onErr);
      w.postMessage({ op: 'trajectory', run, sceneId, modelsBase, motion } satisfies ToPool);
    });
  }
}
