// The simulation side of the page: one SimCore and one Take behind the message protocol of
// protocol.ts. Written against a minimal Endpoint so the same code runs in a module Worker
// (sim.worker.ts attaches `self`), over a MessageChannel, or in Node for tests.
//
// The take is driven only through Take (which plays events with MotionPlayer exactly as
// sim/runMotion.ts does for the CLI), so a take simulated or played here ends in the state (and
// stateHash) that `npx airtime sim <motion.json>` prints for the same events.
//
// Invariant: the core is at the take's last simulated step (core.stepCount === take.length); the
// playhead is at or before it. Poses before the end come from the take's recorded frames.
import { edgeTracks } from '../analysis/edgeTracks';
import { waterSplash } from '../analysis/waterSplash';
import { overlayTrack } from '../analysis/overlays';
import { loadSceneBundle, type ModelReader } from '../model/bundle';
import { ModelError } from '../model/check';
import { checkMotionActions, controlTrackOf, type Motion, type MotionEvent } from '../model/motion';
import type { HudItem, LiveReadout, Verdict } from '../sports/sport';
import type { AirtimeModule } from '../sim/abi';
import { durationSteps } from '../sim/runMotion';
import { SimCore, type EntryMetrics } from '../sim/SimCore';
import { Take } from '../sim/Take';
import { judgeTake, raceScoreOf, sportOf } from '../sports';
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
  take: Take;
  sceneId: string;
  /** The sport's live readout (the HUD), when it has one. */
  readout?: LiveReadout;
}

const copyEvents = (events: readonly MotionEvent[]): MotionEvent[] => events.map((e) => ({ t: e.t, action: e.action, x: e.x, y: e.y }));

const NO_METRICS: EntryMetrics = { cost: 0 };

export function attachSimWorker(endpoint: Endpoint, deps: SimWorkerDeps): void {
  let module: AirtimeModule | undefined;
  let sim: Loaded | undefined;
  let aborted: string | undefined;
  let playhead = 0;
  let finishedSent = false;
  let blownUpSent = false;
  /** The verdict on the finished take, computed once per take. */
  let verdict: Verdict | null | undefined;
  /** Entry metrics of the take's end (what the core reports), cached per take change. */
  let endMetrics: EntryMetrics = NO_METRICS;
  let endMetricsAt = -1;
  /** Metrics last sent, to send them only when they change. */
  let sentTouch: number | undefined = -1;
  let sentSubmerged: number | undefined = -1;
  let sentCost = NaN;
  /** The ghost: the poses of the take before the last optimization (one pose per step). */
  let ghost: Float32Array | null = null;
  let ghostSteps = 0;
  /** The ghost's race score (sports' raceScore), when it is a ride's best run. */
  let ghostScore = -Infinity;
  /** Pose buffers handed back by the page, reused for the next frames. */
  const pool: Float32Array[] = [];
  const ghostPool: Float32Array[] = [];

  const post = (msg: FromWorker, transfer: Transferable[] = []) => endpoint.postMessage(msg, transfer);
  const fail = (kind: ErrorKind, message: string, fatal = false, op2?: ToWorker['op']) => post({ op: 'error', kind, message, fatal, op2 });

  const onAbort = (what: unknown) => {
    aborted = String(what ?? 'abort');
  };

  const stride = () => (sim ? sim.take.stride : 0);

  const takeChanged = () => {
    // The readout starts over with the new take (a seek back alone restarts it too).
    if (sim?.readout) sim.readout = sportOf(sim.core.bundle)?.liveReadout?.(sim.core.bundle);
    finishedSent = false;
    blownUpSent = false;
    verdict = undefined;
    endMetricsAt = -1;
    sentTouch = sentSubmerged = -1;
    sentCost = NaN;
  };

  const currentEndMetrics = (): EntryMetrics => {
    const { core, take } = sim!;
    if (endMetricsAt !== take.length) {
      endMetrics = core.entryMetrics();
      endMetricsAt = take.length;
    }
    return endMetrics;
  };

  /** Metrics as seen at the playhead: the take's end metrics, hidden before they happened. */
  const metricsAt = (): EntryMetrics => {
    const { core, take } = sim!;
    const m = currentEndMetrics();
    if (playhead >= take.length) return m;
    const t = playhead * core.dt;
    if (m.firstTouch === undefined || t < m.firstTouch) return NO_METRICS;
    if (m.submerged === undefined || t < m.submerged) return { firstTouch: m.firstTouch, angleAtTouchDeg: m.angleAtTouchDeg, cost: take.entryCostAt(playhead) };
    return m;
  };

  const takeBuffer = (p: Float32Array[], n: number): Float32Array => {
    let b = p.pop();
    while (b && b.length !== n) b = p.pop();
    return b ?? new Float32Array(n);
  };

  const sendFrame = (cause: FrameCause) => {
    if (!sim) return;
    const { core, take } = sim;
    const n = stride();
    const poses = takeBuffer(pool, n);
    take.copyFrame(playhead, poses);
    const transfer: Transferable[] = [poses.buffer];
    let g: Float32Array | undefined;
    if (ghost && ghostSteps > 0) {
      g = takeBuffer(ghostPool, n);
      const k = Math.min(playhead, ghostSteps);
      for (let i = 0; i < n; i++) g[i] = ghost[k * n + i];
      transfer.push(g.buffer);
    }
    const m = metricsAt();
    const changed = cause !== 'step' || m.firstTouch !== sentTouch || m.submerged !== sentSubmerged || m.cost !== sentCost;
    if (changed) {
      sentTouch = m.firstTouch;
      sentSubmerged = m.submerged;
      sentCost = m.cost;
    }
    post(
      {
        op: 'frame', cause, poses, ghost: g, time: playhead * core.dt, stepCount: playhead,
        finished: take.finished && playhead >= take.length, replay: playhead < take.length,
        takeSteps: take.length, metrics: changed ? { ...m } : undefined, hud: hudAt(), stabilizer: stabilizerAt(), edgeDeg: edgeAt(),
        ghostSteps: g ? ghostSteps : undefined,
      },
      transfer,
    );
  };

  /** The stabilizer's force at the live edge while it acts (for the arrow), else nothing. */
  // (The reading's own array: postMessage copies it.)
  const stabilizerAt = (): [number, number, number] | undefined => {
    const { core } = sim!;
    if (!core.bundle.scene.stabilizer || !atLiveEdge()) return undefined;
    const r = core.stabilizer();
    return r.active ? r.force : undefined;
  };

  /** The edge angle at the live edge (degrees), else nothing. */
  const edgeAt = (): number | undefined => (atLiveEdge() ? sim!.core.edge()?.angleDeg : undefined);

  /** The playhead is the take's last step and the core stands there: its readings are the playhead's. */
  const atLiveEdge = (): boolean => playhead === sim!.take.length && playhead === sim!.core.stepCount;

  /** The sport's live readout at the playhead (none for sports without one). */
  const hudAt = (): HudItem[] | undefined => {
    if (!sim?.readout) return undefined;
    sim.readout.update(sim.take.record(), playhead);
    return sim.readout.read() as HudItem[]; // postMessage copies it
  };

  const judge = (): Verdict | null => {
    if (verdict === undefined) {
      try {
        verdict = judgeTake(sim!.take);
      } catch {
        verdict = null;
      }
    }
    return verdict;
  };

  /** At the end of the take: tells the page once that it finished (or blew up). */
  const checkEnd = () => {
    if (!sim) return;
    const { core, take } = sim;
    if (playhead < take.length) {
      finishedSent = false;
      blownUpSent = false;
      return;
    }
    if (core.blownUp && !blownUpSent) {
      blownUpSent = true;
      const why = core.blowUpMessage() ?? `the simulation blew up at t = ${core.time.toFixed(3)} s`;
      fail(
        'blownUp',
        `${why.charAt(0).toUpperCase()}${why.slice(1)}. ` +
          'Your events are kept: reset (R) to replay the take, or change it and try again.',
      );
    }
    if (!finishedSent && take.finished) {
      finishedSent = true;
      post({
        op: 'finished', stateHash: core.stateHash(), time: core.time, stepCount: core.stepCount,
        blownUp: core.blownUp, metrics: core.entryMetrics(), verdict: judge(), controls: controlsJson(),
      });
    }
  };

  /** The take's control track in the file form, when the palette has channels. */
  const controlsJson = (): Record<string, number[]> | undefined => {
    const { core, take } = sim!;
    const ids = core.bundle.palette.channels.map((c) => c.id);
    return ids.length > 0 ? take.player.controls.toJson(ids) : undefined;
  };

  const postTake = (rev: number, wallMs: number) => {
    const { core, take } = sim!;
    const r = take.last ?? take.summaryNow();
    post({
      op: 'take', rev, events: copyEvents(take.eventList), steps: take.length, stateHash: r.stateHash,
      blownUp: r.blownUp, error: r.error, metrics: core.entryMetrics(), verdict: judge(),
      resumedFrom: r.resumedFrom, wallMs, ghostSteps: ghost ? ghostSteps : 0, tracks: edgeTracks(core.bundle, take.record()),
      splash: waterSplash(core.bundle, take.record()),
      overlay: overlayTrack(core.bundle, take.record()),
      controls: controlsJson(), complete: take.finished,
    });
  };

  const resimulate = (events: readonly MotionEvent[], rev: number) => {
    const { take } = sim!;
    const t0 = performance.now();
    take.simulate(events);
    takeChanged();
    playhead = Math.min(playhead, take.length);
    postTake(rev, performance.now() - t0);
    sendFrame('take');
    checkEnd();
  };

  const keepGhost = (score = -Infinity) => {
    const { take } = sim!;
    ghostScore = score;
    const n = stride();
    const len = take.length;
    if (!ghost || ghost.length < (len + 1) * n) ghost = new Float32Array((take.durationSteps + 1) * n);
    for (let k = 0; k <= len; k++) take.copyFrame(k, ghost, k * n);
    ghostSteps = len;
  };

  const checkEvents = (events: unknown): MotionEvent[] => {
    const { core } = need();
    if (!Array.isArray(events)) throw new ProtocolError('events must be an array');
    const out = copyEvents(events as MotionEvent[]);
    out.forEach((e, i) => {
      if (!core.bundle.palette.action(e.action)) throw new ProtocolError(`event ${i}: "${e.action}" is not a button of this palette`);
      if (!Number.isFinite(e.t) || e.t < 0) throw new ProtocolError(`event ${i}: bad time ${e.t}`);
      if (i > 0 && e.t < out[i - 1].t) throw new ProtocolError(`event ${i}: events must be in time order`);
      e.x = clamp01(e.x);
      e.y = clamp01(e.y);
    });
    return out;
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
    const take = new Take(core, durationSteps(core, motion ?? { scene: msg.sceneId, name: '', events: [] }));
    // A new, empty take starts with the palette's start action, if it has one (a ride's stance).
    const start = bundle.palette.startAction;
    const events: MotionEvent[] = motion?.events.length || !start ? motion?.events ?? [] : [{ t: 0, action: start, x: 0.5, y: 0.5 }];
    sim = { core, take, sceneId: msg.sceneId, readout: sportOf(bundle)?.liveReadout?.(bundle) };
    pool.length = 0;
    ghostPool.length = 0;
    ghost = null;
    ghostSteps = 0;
    playhead = 0;
    post({
      op: 'ready', protocol: PROTOCOL_VERSION, sceneId: msg.sceneId, bodyCount: core.bodyCount, dt: core.dt,
      durationSteps: take.durationSteps, events: copyEvents(events),
    });
    const t0 = performance.now();
    if (bundle.palette.channels.length > 0) {
      // Driven by sticks (a gamepad ride): the take is simulated as the playhead goes,
      // live or replaying its recorded controls, not all at once on load.
      take.player.setControls(controlTrackOf(source, motion ?? { scene: msg.sceneId, name: '', events: [] }, bundle.palette));
      take.rewind(events, true);
    } else take.simulate(events);
    takeChanged();
    postTake(msg.rev ?? 0, performance.now() - t0);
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
        const { take } = need();
        const n0 = stride();
        if (msg.buffer && msg.buffer.length === n0) pool.push(msg.buffer);
        if (msg.ghostBuffer && msg.ghostBuffer.length === n0) ghostPool.push(msg.ghostBuffer);
        const n = Math.max(0, Math.min(MAX_STEPS_PER_REQUEST, Math.floor(Number(msg.steps) || 0)));
        if (msg.controls && take.core.bundle.palette.channels.length > 0 && !(playhead >= take.length && take.finished)) {
          // Riding again from an earlier point cuts the take: the best run so far (the sport's
          // race score: a ride's gates, landed jumps, distance before a fall) stays as the ghost.
          if (playhead < take.length) {
            const score = raceScoreOf(take);
            if (!ghost || score > ghostScore) keepGhost(score);
          }
          if (take.drive(msg.controls, playhead)) takeChanged();
        }
        const target = playhead + n;
        if (target > take.length && !take.finished) {
          take.advance(target - take.length);
          endMetricsAt = -1;
        }
        playhead = Math.min(target, take.length);
        sendFrame('step');
        checkEnd();
        return;
      }
      case 'seek': {
        const { take } = need();
        const s = Math.floor(Number(msg.step));
        playhead = Number.isFinite(s) ? Math.max(0, Math.min(take.length, s)) : 0;
        sendFrame('seek');
        checkEnd();
        return;
      }
      case 'setEvents': {
        need();
        const events = checkEvents(msg.events);
        if (msg.ghost) keepGhost();
        else {
          ghost = null;
          ghostSteps = 0;
        }
        resimulate(events, msg.rev);
        return;
      }
      case 'setAction': {
        const { core, take } = need();
        if (!core.bundle.palette.action(msg.action)) throw new ProtocolError(`"${msg.action}" is not a button of this palette`);
        if (playhead >= take.length && take.finished) throw new ProtocolError('the run is over: go back (R, or drag the playhead) to record more events');
        // A live press lands where the user saw it. A press queued behind another (two Space
        // presses between frames) may be a few steps past the playhead the first one cut the take
        // at: the take is simulated on to it (deterministic, as playing would).
        const seen = Math.floor(Number(msg.step));
        if (msg.live && Number.isFinite(seen) && seen > playhead && seen <= take.durationSteps) {
          if (seen > take.length && !take.finished) take.advance(seen - take.length);
          playhead = Math.min(seen, take.length);
        }
        const step = msg.live && Number.isFinite(seen) ? Math.max(0, Math.min(playhead, seen)) : playhead;
        // A ride's button press keeps the ghost being raced; a palette edit drops it.
        if (core.bundle.palette.channels.length === 0) {
          ghost = null;
          ghostSteps = 0;
        }
        if (msg.live) {
          // Cut the take at the press and go on live from there.
          const { event, index } = take.press(msg.action, clamp01(msg.x), clamp01(msg.y), step);
          takeChanged();
          playhead = take.length;
          post({ op: 'events', rev: msg.rev, events: copyEvents(take.eventList), added: event, index });
          sendFrame('seek');
        } else resimulate(take.withPress(msg.action, clamp01(msg.x), clamp01(msg.y), step).events, msg.rev);
        return;
      }
      case 'retime': {
        need();
        const events = checkEvents(msg.events);
        const { take } = sim!;
        ghost = null;
        ghostSteps = 0;
        take.rewind(events);
        takeChanged();
        playhead = 0;
        sendFrame('retime');
        return;
      }
      case 'stateBefore': {
        const { take } = need();
        const s = take.stateBefore(Math.max(0, Math.floor(Number(msg.step) || 0)));
        if (s && s.step > 0) {
          const bytes = s.bytes.slice();
          post({ op: 'stateBefore', id: msg.id, step: s.step, bytes }, [bytes.buffer]);
        } else post({ op: 'stateBefore', id: msg.id, step: 0 });
        return;
      }
      case 'reset': {
        need();
        playhead = 0;
        sendFrame('seek');
        return;
      }
      case 'snapshot': {
        const { core, take } = need();
        const bytes = take.stateAt(playhead);
        post({ op: 'snapshot', id: msg.id, step: Math.min(playhead, take.length), time: Math.min(playhead, take.length) * core.dt, bytes }, [bytes.buffer]);
        return;
      }
      case 'restore': {
        const { take } = need();
        if (!(msg.bytes instanceof Uint8Array)) throw new ProtocolError('restore needs the bytes of a snapshot');
        ghost = null;
        ghostSteps = 0;
        // Go on from the restored state to the end of the run at once, as after an edit.
        const t0 = performance.now();
        playhead = take.restore(msg.bytes);
        take.advance(take.durationSteps);
        takeChanged();
        postTake(msg.rev, performance.now() - t0);
        sendFrame('take');
        checkEnd();
        return;
      }
      case 'controls': {
        need();
        post({ op: 'controls', controls: controlsJson() ?? {} });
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
        } else if (err instanceof ModelError) fail('model', err.message, false, msg?.op);
        else if (err instanceof ProtocolError) fail('protocol', err.message, false, msg?.op);
        else fail(msg?.op === 'load' ? 'model' : 'sim', err instanceof Error ? err.message : String(err), false, msg?.op);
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
