// The simulation side of the page: one SimCore + MotionPlayer behind the message protocol of
// protocol.ts. Written against a minimal Endpoint so the same code runs in a module Worker
// (sim.worker.ts attaches `self`), over a MessageChannel, or in Node for tests.
//
// The simulation is driven only through SimCore and MotionPlayer.advanceRun, exactly as
// sim/runMotion.ts does for the CLI, so a take played here ends in the state (and stateHash) that
// `npx airtime sim <motion.json>` prints for the same events.
import { loadSceneBundle, type ModelReader } from '../model/bundle';
import { ModelError } from '../model/check';
import { checkMotionActions, type Motion, type MotionEvent } from '../model/motion';
import type { AirtimeModule } from '../sim/abi';
import { FRAME_FLOATS_PER_BODY } from '../sim/abi';
import { MotionPlayer } from '../sim/MotionPlayer';
import { durationSteps } from '../sim/runMotion';
import { SimCore, type EntryMetrics } from '../sim/SimCore';
import {
  MAX_STEPS_PER_REQUEST, PROTOCOL_VERSION,
  type Endpoint, type ErrorKind, type FrameCause, type FromWorker, type LoadMsg, type ToWorker,
} from './protocol';

export interface SimWorkerDeps {
  /** Instantiates the wasm module; onAbort must be wired to the module's abort hook. */
  loadModule(onAbort: (what: unknown) => void): Promise<AirtimeModule>;
  /** A reader for model files under the given models base URL. */
  reader(modelsBase: string): ModelReader;
}

interface Loaded {
  core: SimCore;
  player: MotionPlayer;
  sceneId: string;
  totalSteps: number;
}

const sameMetrics = (a: EntryMetrics | undefined, b: EntryMetrics) =>
  !!a && a.cost === b.cost && a.firstTouch === b.firstTouch && a.submerged === b.submerged;

const copyEvents = (events: readonly MotionEvent[]): MotionEvent[] => events.map((e) => ({ t: e.t, action: e.action, x: e.x, y: e.y }));

export function attachSimWorker(endpoint: Endpoint, deps: SimWorkerDeps): void {
  let module: AirtimeModule | undefined;
  let sim: Loaded | undefined;
  let aborted: string | undefined;
  let finishedSent = false;
  let blownUpSent = false;
  let lastMetrics: EntryMetrics | undefined;
  /** Pose buffers handed back by the page, reused for the next frames. */
  const pool: Float32Array[] = [];

  const post = (msg: FromWorker, transfer: Transferable[] = []) => endpoint.postMessage(msg, transfer);
  const fail = (kind: ErrorKind, message: string, fatal = false) => post({ op: 'error', kind, message, fatal });

  const onAbort = (what: unknown) => {
    aborted = String(what ?? 'abort');
  };

  const frameFloats = () => (sim ? sim.core.bodyCount * FRAME_FLOATS_PER_BODY : 0);

  const sendFrame = (cause: FrameCause) => {
    if (!sim) return;
    const { core, player, totalSteps } = sim;
    const n = frameFloats();
    let poses = pool.pop();
    while (poses && poses.length !== n) poses = pool.pop();
    poses ??= new Float32Array(n);
    core.readFrame(poses);
    const metrics = core.entryMetrics();
    const changed = cause !== 'step' || !sameMetrics(lastMetrics, metrics);
    if (changed) lastMetrics = metrics;
    post(
      {
        op: 'frame', cause, poses, time: core.time, stepCount: core.stepCount,
        finished: player.finished(totalSteps), metrics: changed ? metrics : undefined,
      },
      [poses.buffer],
    );
  };

  const checkEnd = () => {
    if (!sim) return;
    const { core, player, totalSteps } = sim;
    if (core.blownUp && !blownUpSent) {
      blownUpSent = true;
      const why = core.lastError() || `the simulation blew up at t = ${core.time.toFixed(3)} s`;
      fail(
        'blownUp',
        `${why.charAt(0).toUpperCase()}${why.slice(1)}. ` +
          'Your events are kept: reset (R) to replay the take, or change it and try again.',
      );
    }
    if (!finishedSent && player.finished(totalSteps)) {
      finishedSent = true;
      post({
        op: 'finished', stateHash: core.stateHash(), time: core.time, stepCount: core.stepCount,
        blownUp: core.blownUp, metrics: core.entryMetrics(),
      });
    }
  };

  const clearRunFlags = () => {
    finishedSent = false;
    blownUpSent = false;
    lastMetrics = undefined;
  };

  const load = async (msg: LoadMsg) => {
    if (!module) module = await deps.loadModule(onAbort);
    const bundle = await loadSceneBundle(deps.reader(msg.modelsBase), msg.sceneId);
    const motion: Motion | undefined = msg.motion;
    const source = msg.source ?? 'motion';
    if (motion) {
      if (motion.scene !== msg.sceneId) throw new ModelError(source, 'scene', `is "${motion.scene}", but scene "${msg.sceneId}" was loaded`);
      checkMotionActions(source, motion, bundle.palette);
    }
    const core = new SimCore(module, bundle);
    const player = new MotionPlayer(core);
    player.setEvents(motion?.events ?? []);
    const totalSteps = durationSteps(core, motion ?? { scene: msg.sceneId, name: '', events: [] });
    sim = { core, player, sceneId: msg.sceneId, totalSteps };
    pool.length = 0;
    clearRunFlags();
    post({
      op: 'ready', protocol: PROTOCOL_VERSION, sceneId: msg.sceneId, bodyCount: core.bodyCount, dt: core.dt,
      durationSteps: totalSteps, events: copyEvents(player.eventList),
    });
    sendFrame('load');
  };

  const need = (): Loaded => {
    if (!sim) throw new ProtocolError('no scene is loaded yet');
    return sim;
  };

  const handle = async (msg: ToWorker) => {
    switch (msg.op) {
      case 'load':
        await load(msg);
        return;
      case 'step': {
        const { player, totalSteps } = need();
        if (msg.buffer && msg.buffer.length === frameFloats()) pool.push(msg.buffer);
        const n = Math.max(0, Math.min(MAX_STEPS_PER_REQUEST, Math.floor(Number(msg.steps) || 0)));
        // msg.controls is reserved for continuous inputs; the action palette has none.
        if (n > 0 && !player.finished(totalSteps)) player.advanceRun(n, totalSteps);
        sendFrame('step');
        checkEnd();
        return;
      }
      case 'setAction': {
        const { core, player, totalSteps } = need();
        if (player.finished(totalSteps)) throw new ProtocolError('the run is over: reset to t = 0 to record more events');
        if (!core.bundle.palette.action(msg.action)) throw new ProtocolError(`"${msg.action}" is not a button of this palette`);
        const added = player.press(msg.action, clamp01(msg.x), clamp01(msg.y));
        post({ op: 'events', events: copyEvents(player.eventList), added: { ...added } });
        return;
      }
      case 'editEvent': {
        const { core, player } = need();
        const events = copyEvents(player.eventList);
        const i = msg.index;
        if (!Number.isInteger(i) || i < 0 || i >= events.length) throw new ProtocolError(`no event ${i} (the take has ${events.length})`);
        events[i].x = clamp01(msg.x);
        events[i].y = clamp01(msg.y);
        // Events due at the current step have not been applied yet (MotionPlayer applies them
        // before the next step); earlier ones have, so changing one means resimulating from 0.
        const rewound = player.stepOf(events[i].t) < core.stepCount;
        if (rewound) core.reset();
        player.setEvents(events);
        post({ op: 'events', events: copyEvents(player.eventList), edited: i, rewound });
        if (rewound) {
          clearRunFlags();
          sendFrame('reset');
        }
        return;
      }
      case 'reset': {
        const { core, player } = need();
        core.reset();
        player.setEvents(player.eventList);
        clearRunFlags();
        sendFrame('reset');
        return;
      }
      case 'clearEvents': {
        const { player } = need();
        player.setEvents([]);
        post({ op: 'events', events: [] });
        return;
      }
      case 'snapshot': {
        const { core } = need();
        const bytes = core.saveSnapshot();
        post({ op: 'snapshot', id: msg.id, bytes, time: core.time, stepCount: core.stepCount }, [bytes.buffer]);
        return;
      }
      case 'restore': {
        const { core, player } = need();
        core.loadSnapshot(msg.bytes);
        player.setEvents(player.eventList);
        clearRunFlags();
        sendFrame('restore');
        checkEnd();
        return;
      }
      case 'hash': {
        const { core } = need();
        post({ op: 'hash', id: msg.id, stateHash: core.stateHash(), time: core.time, stepCount: core.stepCount });
        return;
      }
      default: {
        const unknown: never = msg;
        throw new ProtocolError(`unknown message ${JSON.stringify((unknown as { op?: unknown })?.op)}`);
      }
    }
  };

  // Messages are served strictly in order; `load` is the only asynchronous one.
  let queue: Promise<void> = Promise.resolve();
  endpoint.addEventListener('message', (ev: MessageEvent) => {
    const msg = ev.data as ToWorker;
    queue = queue.then(async () => {
      if (aborted !== undefined) {
        fail('abort', `The simulation module stopped (${aborted}). Restart the simulation; your events are kept.`, true);
        return;
      }
      try {
        await handle(msg);
      } catch (err) {
        if (aborted !== undefined) {
          sim = undefined;
          fail('abort', `The simulation module stopped (${aborted}). Restart the simulation; your events are kept.`, true);
        } else if (err instanceof ModelError) fail('model', err.message);
        else if (err instanceof ProtocolError) fail('protocol', err.message);
        else fail(msg?.op === 'load' ? 'model' : 'sim', err instanceof Error ? err.message : String(err));
      }
    });
  });
}

function clamp01(v: number): number {
  return Number.isFinite(v) ? Math.min(1, Math.max(0, v)) : 0.5;
}

class ProtocolError extends Error {
  override name = 'ProtocolError';
}
