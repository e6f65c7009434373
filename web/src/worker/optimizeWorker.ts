// One worker of the timing-optimization pool (paper section 3.2): its own wasm module and scene,
// given the saved state at the earliest affected step and the events once per run (`begin`), then
// one sample time at a time (`sample`), each simulated from that state to the end of the scene's
// cost window by sim/optimizeTiming.ts's evaluateTiming. Between runs it also simulates a whole
// motion for the page's exports (`trajectory`), as the CLI's `sim --trajectory` does. Written
// against a minimal Endpoint, like simWorker.ts, so it runs in a Worker or over a MessageChannel in Node.
import { loadSceneBundle, type ModelReader, type SceneBundle } from '../model/bundle';
import type { MotionEvent } from '../model/motion';
import type { AirtimeModule } from '../sim/abi';
import { evaluateTiming } from '../sim/optimizeTiming';
import { SimCore } from '../sim/SimCore';
import type { Endpoint, FromPool, PoolBeginMsg, ToPool } from './protocol';
import { costSoFarOf, sportOf, timingCostOf } from '../sports';
import { findStunt } from '../sports/find';
import { optimizeEvents } from '../sim/optimizeEvents';
import { runMotion } from '../sim/runMotion';
import { trajectoryDocument } from '../exports/trajectory';
import { probeTrack, trunkOf } from '../analysis/probeTrack';

export interface PoolWorkerDeps {
  loadModule(onAbort: (what: unknown) => void): Promise<AirtimeModule>;
  reader(modelsBase: string): ModelReader;
}

export function attachOptimizeWorker(endpoint: Endpoint, deps: PoolWorkerDeps): void {
  let module: AirtimeModule | undefined;
  let core: SimCore | undefined;
  let bundleKey = '';
  let run: PoolBeginMsg | undefined;
  let events: MotionEvent[] = [];
  let aborted: string | undefined;
  const post = (m: FromPool, transfer: Transferable[] = []) => endpoint.postMessage(m, transfer);

  const coreFor = async (modelsBase: string, sceneId: string): Promise<SimCore> => {
    if (!module) module = await deps.loadModule((what) => (aborted = String(what ?? 'abort')));
    const key = `${modelsBase}|${sceneId}`;
    if (!core || key !== bundleKey) {
      const bundle: SceneBundle = await loadSceneBundle(deps.reader(modelsBase), sceneId);
      core = new SimCore(module, bundle);
      bundleKey = key;
    }
    return core;
  };

  const begin = async (msg: PoolBeginMsg) => {
    await coreFor(msg.modelsBase, msg.sceneId);
    run = msg;
    events = msg.events.map((e) => ({ ...e }));
    post({ op: 'ready', run: msg.run });
  };

  let queue: Promise<void> = Promise.resolve();
  endpoint.addEventListener('message', (ev: MessageEvent) => {
    const msg = ev.data as ToPool;
    queue = queue.then(async () => {
      try {
        if (aborted) throw new Error(`the simulation module stopped (${aborted})`);
        if (msg.op === 'begin') await begin(msg);
        else if (msg.op === 'trajectory') {
          const c = await coreFor(msg.modelsBase, msg.sceneId);
          run = undefined; // the core's state is this run's now
          const result = runMotion(c, msg.motion, { trajectory: true, source: 'the take' });
          post({ op: 'trajectory', run: msg.run, doc: trajectoryDocument(c.bundle, result), stateHash: result.stateHash });
        } else if (msg.op === 'probe') {
          const c = await coreFor(msg.modelsBase, msg.sceneId);
          run = undefined;
          const track = probeTrack(c, msg.motion, trunkOf(c.bundle.character), costSoFarOf);
          const arrays = [track.contactCount, track.contacts, track.balance, track.net, track.edgeDeg, track.stabilizer, track.dofAngles, track.dofTargets, track.cost, track.somersault, track.twist];
          post({ op: 'probe', run: msg.run, track }, arrays.map((a) => a.buffer));
        } else if (msg.op === 'optimizeEvents') {
          const c = await coreFor(msg.modelsBase, msg.sceneId);
          run = undefined;
          const r = optimizeEvents(c, msg.events, msg.indices, { step: msg.startStep, bytes: msg.bytes }, msg.durationSteps, timingCostOf, {
            iterations: msg.iterations, range: msg.range,
            onEvaluation: (n, best) => { if (n % 4 === 0) post({ op: 'eventsProgress', run: msg.run, evaluations: n, best }); },
          });
          post({ op: 'eventsDone', run: msg.run, events: r.events, cost: r.cost, previous: r.previous, evaluations: r.evaluations });
        } else if (msg.op === 'find') {
          const c = await coreFor(msg.modelsBase, msg.sceneId);
          run = undefined;
          const target = sportOf(c.bundle)?.findTarget?.(msg.code);
          if (!target) throw new Error(`${msg.code} is not a stunt the ${c.bundle.scene.sport} judge can name`);
          // The page cancels by terminating the worker: the search runs to its end or its budget.
          const r = findStunt(c, c.bundle, target, msg.starts, {
            budget: msg.budget, seed: msg.seed,
            onBest: (p, motion) => post({ op: 'findBest', run: msg.run, evaluations: p.evaluations, seconds: p.seconds, value: p.value, summary: p.verdict?.summary ?? null, motion }),
          });
          post({ op: 'found', run: msg.run, found: r.found, evaluations: r.evaluations, seconds: r.seconds, summary: r.verdict?.summary ?? null, motion: r.motion });
        }
        else if (msg.op === 'sample') {
          if (!run || !core || run.run !== msg.run) return; // a sample of a cancelled run
          const [cost] = evaluateTiming(core, events, run.eventIndex, [msg.t], { step: run.startStep, bytes: run.bytes }, run.durationSteps, timingCostOf);
          post({ op: 'cost', run: msg.run, index: msg.index, cost });
        }
      } catch (err) {
        post({ op: 'error', run: (msg as { run?: number }).run ?? -1, message: err instanceof Error ? err.message : String(err) });
      }
    });
  });
}
