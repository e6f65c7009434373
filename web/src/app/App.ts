// The page: wires the simulation worker, the 3D view, the action palette, the timeline, the
// optimizer pool and the gallery; paces playback against the wall clock; keeps the motion's edit
// history, autosave, files and share links.
//
// The worker holds the take (every edit resimulates it to the end from its nearest saved state,
// as fast as it can); the page moves a playhead through it. Pacing: each animation frame adds
// (wall dt x speed) to an accumulator and, when no step request is in flight, asks the worker for
// floor(accumulator / dt) steps. The wall dt and the accumulator are clamped, so a slow frame slows
// playback down instead of spiralling. The view interpolates between the last two frames.
//
// Editing (paper section 3.2): every change of the events (press, parameter change, drag, delete,
// retiming, optimization, clear) is one entry of the undo history. A press while playing cuts the
// take at the playhead and goes on live; a press while paused inserts the event at the playhead.
import { loadIndex, loadSceneBundle, type ModelIndex, type SceneBundle } from '../model/bundle';
import { ModelError } from '../model/check';
import { motionFromLink, motionToLink } from '../model/link';
import { MAX_MOTION_BYTES, parseMotion, serializeMotion, type Motion, type MotionEvent } from '../model/motion';
import { fetchReader } from '../model/readers';
import { sportById, sportOf } from '../sports';
import type { Verdict } from '../sports/sport';
import { pickBest, planTiming, firstAffectedStep, DEFAULT_RANGE, DEFAULT_SAMPLES } from '../sim/optimizeTiming';
import type { EntryMetrics } from '../sim/SimCore';
import { SceneView, WebGLUnavailableError } from '../render/SceneView';
import { Gallery } from '../ui/Gallery';
import { Palette } from '../ui/Palette';
import { Timeline } from '../ui/Timeline';
import type { FromWorker, TakeMsg } from '../worker/protocol';
import { CancelledError, OptimizerPool } from './OptimizerPool';
import { SimClient } from './SimClient';
import { copyEvents, TakeEdits } from './TakeEdits';

export const SPEEDS = [1, 0.5, 0.25, 0.1] as const;
const MAX_WALL_DT = 0.1; // s of wall time one animation frame may account for
const MAX_BACKLOG_WALL = 0.15; // s of wall time the accumulator may hold
export const AUTOSAVE_KEY = 'airtime.autosave.v1';
const AUTOSAVE_DELAY_MS = 400;
const MAX_HISTORY = 200;

export interface TestInfo {
  readonly ready: boolean;
  readonly time: number;
  readonly events: MotionEvent[];
  /** Hash of the final state when the playhead reached the end of the take (null elsewhere). */
  readonly finishedHash: string | null;
  /** Final hash of the current take, known as soon as it is simulated to its end. */
  readonly takeHash: string | null;
  /** Entry cost of the current take (null before it is simulated to the end, or without entry). */
  readonly takeCost: number | null;
  readonly verdictCode: string | null;
  readonly takeSteps: number;
  readonly framesRendered: number;
  readonly framesReceived: number;
  readonly segmentCount: number;
  readonly playing: boolean;
  readonly speed: number;
  readonly metrics: EntryMetrics | null;
  readonly lastError: string | null;
  readonly undoDepth: number;
  readonly redoDepth: number;
  readonly retiming: boolean;
  readonly optimizing: boolean;
  readonly ghostSteps: number;
  readonly ghostVisible: boolean;
  readonly selected: number;
  readonly poolSize: number;
  /** Edits sent to the worker whose resimulated take has not come back yet. */
  readonly busy: boolean;
  segmentNames(): string[];
  /** A body's on-screen centre in page CSS pixels (null without a 3D view). */
  project(bodyName: string): { x: number; y: number; visible: boolean } | null;
  projectGhost(bodyName: string): { x: number; y: number; visible: boolean } | null;
}

interface Retiming {
  before: MotionEvent[];
  /** The events that keep their time (t = 0: the start position and stance). */
  fixed: number;
  /** The events to retime, in their original order. */
  queue: MotionEvent[];
  /** How many have been given a new time. */
  next: number;
  /** A press is on its way to the worker. */
  waiting: boolean;
  /** The run ended or all events were retimed: commit once the last press came back. */
  ending: boolean;
  retimed: MotionEvent[];
}

function $<T extends HTMLElement>(id: string): T {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html has no #${id}`);
  return el as T;
}

export class App {
  private readonly el = {
    viewport: $('viewport'), viewMessage: $('view-message'), palette: $('palette'), timeline: $('timeline'),
    eventDetail: $('event-detail'), play: $<HTMLButtonElement>('btn-play'), reset: $<HTMLButtonElement>('btn-reset'),
    retime: $<HTMLButtonElement>('btn-retime'), retimeStatus: $('retime-status'),
    undo: $<HTMLButtonElement>('btn-undo'), redo: $<HTMLButtonElement>('btn-redo'), clear: $<HTMLButtonElement>('btn-clear'),
    del: $<HTMLButtonElement>('btn-delete'), speed: $<HTMLSelectElement>('speed'), motions: $<HTMLSelectElement>('motion-select'), scenes: $<HTMLSelectElement>('scene-select'),
    galleryBtn: $<HTMLButtonElement>('btn-gallery'), gallery: $('gallery'),
    exportTake: $<HTMLButtonElement>('btn-export'), importTake: $<HTMLInputElement>('import-file'),
    share: $<HTMLButtonElement>('btn-share'), sharePanel: $('share-panel'), shareLink: $<HTMLInputElement>('share-link'),
    shareCopy: $<HTMLButtonElement>('btn-share-copy'), shareStatus: $('share-status'),
    optSamples: $<HTMLInputElement>('opt-samples'), optRange: $<HTMLInputElement>('opt-range'),
    optimize: $<HTMLButtonElement>('btn-optimize'), optProgressRow: $('opt-progress-row'),
    optProgress: $<HTMLProgressElement>('opt-progress'), optProgressText: $('opt-progress-text'),
    optCancel: $<HTMLButtonElement>('btn-opt-cancel'), optResult: $('opt-result'),
    ghostToggle: $<HTMLInputElement>('ghost-toggle'), ghostLegend: $('ghost-legend'),
    verdict: $('judge-verdict'), dropOverlay: $('drop-overlay'),
    simTime: $('sim-time'), entryCost: $('entry-cost'), entryDetail: $('entry-detail'), stateHash: $('state-hash'),
    message: $('status-message'), sceneName: $('scene-name'), takeName: $('take-name'),
    errorBanner: $('error-banner'), errorText: $('error-text'), errorAction: $<HTMLButtonElement>('error-action'),
    errorDismiss: $<HTMLButtonElement>('error-dismiss'),
  };

  private client: SimClient;
  private pool = new OptimizerPool();
  private view: SceneView | null = null;
  private palette: Palette;
  private timeline: Timeline;
  private gallery: Gallery;
  private index?: ModelIndex;
  private bundle?: SceneBundle;
  private modelsBase: string;

  private ready = false;
  private dt = 0.001;
  private durationSteps = 0;
  private events: MotionEvent[] = [];
  private selected = -1;
  /** The selection was made on the timeline: a press in its button changes its parameters. */
  private armed = false;
  private playing = false;
  private autoplay = false;
  private speed = 1;
  /** The playhead is at the end of a finished take. */
  private finished = false;
  private takeSteps = 0;
  private finalHash: string | null = null;
  private takeHash: string | null = null;
  private takeCost: number | null = null;
  private verdict: Verdict | null = null;
  private metrics: EntryMetrics | null = null;
  private takeName = 'untitled take';
  private motionDuration: number | undefined;
  private presetIndex = -1;
  private pendingTake: { name: string; duration?: number; preset: number; note?: string } | null = null;
  private motionChoice = '';
  private lastError: string | null = null;
  private fatal = false;
  private workerHasSim = false;

  // Edits and history: the take's events, their revisions and undo live in `edits`; `events`
  // below is what the timeline shows (during a retiming run, the retimed view).
  private readonly edits = new TakeEdits(MAX_HISTORY);
  private retiming: Retiming | null = null;
  private optimizing = false;
  private ghostSteps = 0;
  private autosaveTimer = 0;
  private restoredNote: string | null = null;

  // Frames: the last two received, for interpolation; arrival times in ms.
  private prev: Float32Array | null = null;
  private curr: Float32Array | null = null;
  private gPrev: Float32Array | null = null;
  private gCurr: Float32Array | null = null;
  private prevT = 0;
  private currT = 0;
  private prevArrival = 0;
  private currArrival = 0;
  private framesReceived = 0;
  private acc = 0;
  private lastTick = -1;
  private shownTime = '';
  private posesStale = true;
  // Scrubbing: one seek in flight, the latest wanted step kept.
  private seekInFlight = false;
  private seekWanted = -1;
  private wasPlayingBeforeScrub = false;

  constructor() {
    const el = this.el;
    this.modelsBase = new URL('models/', document.baseURI).href;
    this.client = new SimClient({
      onMessage: (m) => this.onWorker(m),
      onWorkerError: (msg) => this.showError(`The simulation worker failed: ${msg}`, true),
    });
    try {
      this.view = new SceneView(el.viewport, (lost) => {
        if (lost) this.viewMessage('The 3D view lost its WebGL context. It will come back when the browser restores it; the simulation keeps running.');
        else this.viewMessage(null);
      });
    } catch (err) {
      const why = err instanceof WebGLUnavailableError ? err.message : String(err);
      this.viewMessage(`3D view unavailable: WebGL could not start (${why}). The simulation, palette and timeline still work.`);
    }
    this.palette = new Palette(el.palette, (a, x, y, shift) => this.press(a, x, y, shift), () => this.say('Wait for the simulation to be ready.'));
    this.timeline = new Timeline(el.timeline, {
      select: (i) => this.select(i, true),
      move: (i, t) => this.moveEvent(i, t),
      scrub: (t, done) => this.scrub(t, done),
    });
    this.gallery = new Gallery(el.gallery, (i) => {
      this.showGallery(false);
      this.choosePreset(i);
    }, () => this.showGallery(false));
    this.wire();
    requestAnimationFrame((t) => this.tick(t));
  }

  // ------------------------------------------------------------------ start-up and loading

  async start(): Promise<void> {
    this.say('Loading models…');
    const read = fetchReader(this.modelsBase);
    try {
      this.index = await loadIndex(read);
    } catch (err) {
      this.showError(`Could not load the model index: ${errText(err)}`, false);
      return;
    }
    const sc = this.el.scenes;
    sc.replaceChildren(...this.index.scenes.map((s) => option(s.id, `${s.name} (${s.sport})`)));
    const m = this.el.motions;
    m.replaceChildren();
    m.appendChild(option('', 'New take (empty)'));
    this.index.motions.forEach((mo, i) => m.appendChild(option(String(i), mo.code ? `${mo.code} — ${mo.name}` : mo.name)));
    const sportOfScene = new Map(this.index.scenes.map((s) => [s.id, s.sport]));
    this.gallery.build(this.index.motions.map((mo, i) => ({ index: i, file: mo.file, code: mo.code, name: mo.name, scene: mo.scene })),
      (e) => (e.code ? sportById(sportOfScene.get(e.scene) ?? '')?.readCode(e.code) : undefined));

    // What to open: a share link in the URL wins, then the motion saved in this browser.
    let motion: Motion | undefined;
    let source: string | undefined;
    let note: string | undefined;
    if (location.hash.includes('motion=')) {
      try {
        motion = motionFromLink(location.href);
        source = 'share link';
        note = `Opened “${motion!.name}” from the share link.`;
        this.dropFragment();
      } catch (err) {
        this.showError(`Could not open the link in the address bar: ${errText(err)}`, false);
      }
    }
    if (!motion) {
      const saved = this.readAutosave();
      if (saved) {
        motion = saved.motion;
        source = 'the motion saved in this browser';
        note = `Restored “${saved.motion.name}” (${saved.motion.events.length} event${saved.motion.events.length === 1 ? '' : 's'}) from this browser${saved.savedAt ? `, saved ${new Date(saved.savedAt).toLocaleString()}` : ''}.`;
      }
    }
    this.restoredNote = note ?? null;
    await this.loadScene(motion?.scene ?? this.index.scenes[0].id, motion, source, false, -1);
  }

  private async loadScene(sceneId: string, motion?: Motion, source?: string, autoplay = false, preset = -1): Promise<void> {
    this.cancelModes();
    this.ready = false;
    this.playing = false;
    this.updateButtons();
    try {
      if (!this.bundle || this.bundle.scene.id !== sceneId) {
        const bundle = await loadSceneBundle(fetchReader(this.modelsBase), sceneId, this.index);
        this.bundle = bundle;
        this.palette.build(bundle.palette);
        this.timeline.setPalette(bundle.palette);
        this.view?.build(bundle);
        this.el.sceneName.textContent = bundle.scene.name;
        this.el.scenes.value = bundle.scene.id;
      }
    } catch (err) {
      this.showError(errText(err), false);
      this.el.scenes.value = this.bundle?.scene.id ?? '';
      this.ready = this.workerHasSim;
      this.updateButtons();
      return;
    }
    this.pendingTake = { name: motion?.name ?? 'untitled take', duration: motion?.duration, preset };
    // The take on screen is going: no hash or verdict of it may stand for the one loading.
    this.takeHash = null;
    this.verdict = null;
    this.showTakeState();
    this.autoplay = autoplay;
    this.view?.recenter();
    this.say('Starting the simulation…');
    this.client.load(sceneId, this.modelsBase, motion, source, this.edits.bump());
  }

  private async loadMotionFile(file: string, autoplay: boolean, preset: number): Promise<void> {
    try {
      const text = await fetchReader(this.modelsBase)(file);
      const motion = parseMotion(file, text);
      await this.loadScene(motion.scene, motion, file, autoplay, preset);
    } catch (err) {
      this.showError(errText(err), false);
      this.el.motions.value = this.motionChoice;
    }
  }

  private choosePreset(i: number): void {
    const mo = this.index?.motions[i];
    if (!mo) return;
    this.el.motions.value = String(i);
    void this.loadMotionFile(mo.file, true, i);
  }

  // ------------------------------------------------------------------ worker messages

  private onWorker(msg: FromWorker): void {
    switch (msg.op) {
      case 'ready':
        this.ready = true;
        this.workerHasSim = true;
        this.fatal = false;
        this.dt = msg.dt;
        this.durationSteps = msg.durationSteps;
        this.timeline.setDuration(msg.durationSteps * msg.dt, msg.dt);
        this.timeline.setCurve(null);
        this.ghostSteps = 0;
        this.finished = false;
        this.finalHash = null;
        this.edits.load(msg.events);
        this.setEvents(msg.events, -1, false);
        if (this.pendingTake) {
          this.takeName = this.pendingTake.name;
          this.motionDuration = this.pendingTake.duration;
          this.presetIndex = this.pendingTake.preset;
          this.el.takeName.textContent = this.takeName;
          this.pendingTake = null;
        }
        this.gallery.mark(this.presetIndex);
        this.motionChoice = this.el.motions.value = this.presetIndex >= 0 ? String(this.presetIndex) : '';
        this.hideError();
        this.playing = this.autoplay;
        this.autoplay = false;
        this.say(this.restoredNote ?? (this.playing ? 'Playing.' : 'Ready. Press Play (Space) to run; press palette buttons to act at the playhead.'));
        this.restoredNote = null;
        this.scheduleAutosave();
        this.updateButtons();
        break;
      case 'take':
        this.onTake(msg);
        break;
      case 'frame': {
        const now = performance.now();
        if (this.prev) this.client.recycle(this.prev);
        this.prev = this.curr;
        this.curr = msg.poses;
        if (this.gPrev) this.client.recycleGhost(this.gPrev);
        this.gPrev = this.gCurr;
        this.gCurr = msg.ghost ?? null;
        if (!this.gCurr && this.gPrev) {
          this.client.recycleGhost(this.gPrev);
          this.gPrev = null;
        }
        this.framesReceived++;
        this.posesStale = true;
        this.takeSteps = msg.takeSteps;
        this.timeline.setTakeEnd(msg.takeSteps * this.dt);
        if (msg.cause !== 'step' || !this.prev || this.prev.length !== this.curr.length) {
          // A jump (load, seek, edit): no interpolation across it.
          if (this.prev && this.prev.length === this.curr.length) this.prev.set(this.curr);
          else this.prev = null;
          if (this.gPrev && this.gCurr && this.gPrev.length === this.gCurr.length) this.gPrev.set(this.gCurr);
          this.prevT = this.currT = msg.time;
          this.prevArrival = this.currArrival = now;
        } else {
          this.prevT = this.currT;
          this.currT = msg.time;
          this.prevArrival = this.currArrival;
          this.currArrival = now;
        }
        if (msg.metrics) {
          this.metrics = msg.metrics;
          this.showMetrics();
        }
        if (msg.cause === 'seek') {
          this.seekInFlight = false;
          if (this.seekWanted >= 0 && this.seekWanted !== msg.stepCount) this.sendSeek(this.seekWanted);
          this.seekWanted = -1;
        }
        const was = this.finished;
        this.finished = msg.finished;
        if (!msg.finished) this.finalHash = null;
        if (msg.finished && this.playing) {
          this.playing = false;
          if (this.retiming) this.endRetime();
        }
        if (was !== this.finished || msg.cause !== 'step') this.updateButtons();
        break;
      }
      case 'events': {
        // A live press came back: the take is cut there and goes on live.
        if (msg.rev !== this.edits.revision) break;
        this.takeHash = null;
        this.takeCost = null;
        this.verdict = null;
        this.showTakeState();
        const r = this.retiming;
        if (r) {
          r.waiting = false;
          r.retimed = msg.events.map((e) => ({ ...e }));
          this.setEvents(this.retimeView(), -1, false);
          if (r.ending || r.next >= r.queue.length) this.endRetime();
          else this.showRetimeStatus();
          break;
        }
        this.edits.accept(msg.rev, msg.events);
        this.setEvents(msg.events, msg.index, false);
        const a = this.bundle?.palette.action(msg.added.action);
        this.say(`Recorded “${a?.label ?? msg.added.action}” at ${msg.added.t.toFixed(3)} s (x ${msg.added.x.toFixed(2)}, y ${msg.added.y.toFixed(2)}) — going on live from there.`);
        this.scheduleAutosave();
        break;
      }
      case 'finished':
        this.finished = true;
        this.playing = false;
        this.finalHash = msg.stateHash;
        this.metrics = msg.metrics;
        this.showMetrics();
        if (!this.takeHash) {
          // A live run reached its end: now the take is complete.
          this.takeHash = msg.stateHash;
          this.takeCost = msg.metrics.submerged !== undefined ? msg.metrics.cost : null;
          this.verdict = msg.verdict;
          this.showTakeState();
        }
        if (this.retiming) this.endRetime();
        this.say(msg.blownUp
          ? 'The run stopped early: the simulation became unstable.'
          : `Run finished at ${msg.time.toFixed(3)} s. Play replays the take; edit it and it resimulates at once.`);
        this.updateButtons();
        break;
      case 'stateBefore':
      case 'hash':
      case 'snapshot':
        break;
      case 'error':
        if (msg.kind === 'blownUp') this.playing = false;
        if (msg.op2 === 'setAction' && this.retiming) this.retiming.waiting = false;
        // A refused edit is withdrawn: the page shows the events the worker kept.
        if ((msg.op2 === 'setAction' || msg.op2 === 'setEvents') && this.edits.refuse(this.edits.revision) && !this.retiming)
          this.setEvents(this.edits.events, -1, false);
        this.showError(msg.message, msg.fatal);
        if (msg.fatal) this.workerHasSim = false;
        if (msg.kind === 'model' && !this.ready) {
          // The worker kept its previous simulation, if it had one: carry on with it.
          this.ready = this.workerHasSim;
          this.pendingTake = null;
          this.autoplay = false;
          this.restoredNote = null;
          this.el.motions.value = this.motionChoice;
          this.say(this.ready ? 'That motion could not be loaded; the previous take is still here.' : 'The scene could not be loaded.');
        }
        this.updateButtons();
        break;
      default: {
        const never: never = msg;
        void never;
      }
    }
  }

  private onTake(msg: TakeMsg): void {
    if (!this.edits.accept(msg.rev, msg.events)) return; // a newer edit is on its way
    this.takeHash = msg.stateHash;
    this.takeCost = msg.metrics.submerged !== undefined ? msg.metrics.cost : null;
    this.verdict = msg.verdict;
    this.ghostSteps = msg.ghostSteps;
    this.takeSteps = msg.steps;
    this.timeline.setTakeEnd(msg.steps * this.dt);
    // A paused press comes back here with the inserted event: select it.
    const sel = this.selected >= 0 && this.selected < msg.events.length ? this.selected : -1;
    if (!sameEvents(msg.events, this.events)) {
      const idx = firstDiff(this.events, msg.events);
      this.setEvents(msg.events, idx < msg.events.length && msg.events.length > this.events.length ? idx : sel, this.armed && msg.events.length === this.events.length);
      this.scheduleAutosave();
    }
    this.showTakeState();
    if (msg.blownUp) this.say(`The edited take blows up at ${(msg.steps * this.dt).toFixed(3)} s: ${msg.error ?? 'unstable simulation'}. Undo (Ctrl+Z) to go back.`);
    this.updateButtons();
  }

  // ------------------------------------------------------------------ frame loop

  private tick(now: number): void {
    requestAnimationFrame((t) => this.tick(t));
    const wallDt = this.lastTick < 0 ? 0 : Math.min(MAX_WALL_DT, Math.max(0, (now - this.lastTick) / 1000));
    this.lastTick = now;

    if (this.playing && this.ready && !this.finished && !this.fatal) {
      this.acc = Math.min(this.acc + wallDt * this.speed, MAX_BACKLOG_WALL * this.speed + this.dt);
      if (!this.client.inFlight) {
        const n = Math.floor(this.acc / this.dt + 1e-9);
        if (n > 0) {
          this.acc -= n * this.dt;
          this.client.step(n);
        }
      }
    } else this.acc = 0;

    let alpha = 1;
    if (this.currArrival > this.prevArrival) alpha = Math.min(1, (now - this.currArrival) / (this.currArrival - this.prevArrival));
    if (alpha < 0) alpha = 0;
    const shown = this.prevT + (this.currT - this.prevT) * alpha;
    if (this.view) {
      const showGhost = this.el.ghostToggle.checked && this.gCurr !== null && this.ghostSteps > 0;
      this.view.setGhostVisible(showGhost);
      // Only re-pose (and so redraw) when something moved; an idle paused view costs nothing.
      if (this.curr && this.posesStale) {
        this.view.setPoses(this.prev ?? this.curr, this.curr, alpha);
        if (showGhost) this.view.setGhostPoses(this.gPrev ?? this.gCurr!, this.gCurr!, alpha);
        this.posesStale = alpha < 1;
      }
      this.view.render();
    }
    this.timeline.setTime(shown);
    const text = `${this.currT.toFixed(3)} s`;
    if (text !== this.shownTime) {
      this.shownTime = text;
      this.el.simTime.textContent = text;
    }
  }

  // ------------------------------------------------------------------ edits

  /** Makes `events` the take (one undoable edit) and resimulates it. */
  private edit(events: MotionEvent[], label: string, opts: { ghost?: boolean; keepCurve?: boolean; select?: number; armed?: boolean } = {}): void {
    if (!this.ready || this.fatal) return;
    const r = this.edits.change(events, label);
    this.apply(r.events, r.rev, opts);
  }

  /** Shows `events` and has the worker resimulate them as revision `rev`. */
  private apply(events: MotionEvent[], rev: number, opts: { ghost?: boolean; keepCurve?: boolean; select?: number; armed?: boolean } = {}): void {
    if (!opts.keepCurve) this.timeline.setCurve(null);
    this.takeHash = null;
    this.takeCost = null;
    this.verdict = null;
    const sel = opts.select ?? (this.selected < events.length ? this.selected : -1);
    this.setEvents(events, sel, opts.armed ?? (this.armed && sel === this.selected));
    this.showTakeState();
    this.client.setEvents(copyEvents(events), rev, opts.ghost ?? false);
    this.scheduleAutosave();
    this.updateButtons();
  }

  undo(): void {
    if (!this.ready || this.fatal) return;
    if (this.retiming) {
      this.cancelRetime();
      return;
    }
    const r = this.edits.undo();
    if (!r) {
      this.say('Nothing to undo.');
      return;
    }
    this.apply(r.events, r.rev);
    this.say(`Undid: ${r.label}.`);
  }

  redo(): void {
    if (!this.ready || this.fatal || this.retiming) return;
    const r = this.edits.redo();
    if (!r) {
      this.say('Nothing to redo.');
      return;
    }
    this.apply(r.events, r.rev);
    this.say(`Redid: ${r.label}.`);
  }

  private label(e: MotionEvent | undefined): string {
    if (!e) return 'event';
    return `“${this.bundle?.palette.action(e.action)?.label ?? e.action}”`;
  }

  private press(action: string, x: number, y: number, shift: boolean): void {
    if (!this.ready || this.fatal) return;
    if (this.retiming) {
      this.say('Retiming: press Space for the next event (Esc cancels).');
      return;
    }
    const sel = this.events[this.selected];
    if ((this.armed || shift) && sel && sel.action === action) {
      // Offline adjustment of the selected event's two parameters.
      const events = copyEvents(this.events);
      events[this.selected] = { ...sel, x, y };
      this.edit(events, `change ${this.label(sel)}’s parameters`, { armed: this.armed });
      this.say(`Changed ${this.label(sel)} at ${sel.t.toFixed(3)} s to x ${x.toFixed(2)}, y ${y.toFixed(2)}; resimulating.`);
      return;
    }
    if (shift) {
      this.say('Shift+press changes the selected event: first click its marker on the timeline, then press in its button.');
      return;
    }
    if (this.finished) {
      this.say('The playhead is at the end of the take. Press R or drag the playhead back to record an action earlier.');
      return;
    }
    const rev = this.edits.request(`record ${this.label({ action, t: 0, x, y })}`);
    this.timeline.setCurve(null);
    this.client.press(action, x, y, this.playing, rev, Math.round(this.currT / this.dt));
    if (!this.playing) {
      this.takeHash = null;
      this.verdict = null;
      this.showTakeState();
      const a = this.bundle?.palette.action(action);
      this.say(`Inserted “${a?.label ?? action}” at ${this.currT.toFixed(3)} s (x ${x.toFixed(2)}, y ${y.toFixed(2)}); resimulating.`);
      this.selected = -1;
    }
  }

  private moveEvent(i: number, t: number): void {
    const e = this.events[i];
    if (!e || this.retiming) {
      this.setEvents(this.events, this.selected, this.armed);
      return;
    }
    const events = copyEvents(this.events);
    events[i] = { ...e, t };
    this.edit(events, `move ${this.label(e)} to ${t.toFixed(3)} s`, { select: i, armed: true });
    this.say(`Moved ${this.label(e)} from ${e.t.toFixed(3)} s to ${t.toFixed(3)} s; resimulating.`);
  }

  deleteSelected(): void {
    const e = this.events[this.selected];
    if (!e || this.retiming) {
      this.say('Select an event on the timeline first, then delete it.');
      return;
    }
    const events = copyEvents(this.events);
    events.splice(this.selected, 1);
    this.edit(events, `delete ${this.label(e)}`, { select: -1, armed: false });
    this.say(`Deleted ${this.label(e)} at ${e.t.toFixed(3)} s. Undo (Ctrl+Z) brings it back.`);
  }

  clearTake(): void {
    if (!this.ready || this.events.length === 0) return;
    this.cancelModes();
    this.playing = false;
    this.edit([], 'clear all events', { select: -1, armed: false });
    this.sendSeek(0);
    this.say('All events removed (undo brings them back). Press palette buttons while playing or paused to record a new take.');
  }

  // ------------------------------------------------------------------ playback

  togglePlay(): void {
    if (!this.ready || this.fatal) return;
    if (this.finished) {
      this.sendSeek(0);
      this.finished = false;
      this.playing = true;
    } else this.playing = !this.playing;
    this.say(this.playing ? 'Playing.' : 'Paused.');
    this.updateButtons();
  }

  reset(): void {
    if (!this.ready) return;
    if (this.retiming) this.cancelRetime();
    this.playing = false;
    this.finished = false;
    this.finalHash = null;
    this.sendSeek(0);
    if (!this.fatal) this.hideError();
    this.say('Playhead at t = 0. The take is kept: Play replays it.');
    this.updateButtons();
  }

  private sendSeek(step: number): void {
    if (this.seekInFlight) {
      this.seekWanted = step;
      return;
    }
    this.seekInFlight = true;
    this.client.seek(step);
  }

  private scrub(t: number, done: boolean): void {
    if (!this.ready || this.fatal || this.retiming) return;
    if (!this.wasPlayingBeforeScrub && this.playing) {
      this.wasPlayingBeforeScrub = true;
      this.playing = false;
    }
    const step = Math.max(0, Math.min(this.takeSteps, Math.round(t / this.dt)));
    this.sendSeek(step);
    if (done) {
      if (this.wasPlayingBeforeScrub) this.playing = true;
      this.wasPlayingBeforeScrub = false;
      this.say(`Playhead at ${(step * this.dt).toFixed(3)} s${step >= this.takeSteps && this.takeSteps > 0 ? ' (the end of the simulated take)' : ''}.`);
      this.updateButtons();
    }
  }

  setSpeed(s: number): void {
    if (!SPEEDS.includes(s as (typeof SPEEDS)[number])) return;
    this.speed = s;
    this.el.speed.value = String(s);
    this.say(`Speed ${s === 1 ? 'real time' : `${s}× (slow motion)`}.`);
  }

  // ------------------------------------------------------------------ retiming (paper section 3.2)

  toggleRetime(): void {
    if (this.retiming) {
      this.cancelRetime();
      return;
    }
    if (!this.ready || this.fatal || this.optimizing) return;
    const fixed = this.events.filter((e) => Math.round(e.t / this.dt) === 0).length;
    const queue = this.events.slice(fixed).map((e) => ({ ...e }));
    if (queue.length === 0) {
      this.say('Nothing to retime: record some events after t = 0 first.');
      return;
    }
    this.retiming = { before: copyEvents(this.events), fixed, queue, next: 0, waiting: false, ending: false, retimed: copyEvents(this.events.slice(0, fixed)) };
    this.timeline.setCurve(null);
    this.takeHash = null;
    this.verdict = null;
    this.showTakeState();
    this.select(-1, false);
    this.client.retime(copyEvents(this.events.slice(0, fixed)));
    this.edits.bump();
    this.finished = false;
    this.playing = true;
    this.setEvents(this.retimeView(), -1, false);
    this.showRetimeStatus();
    this.updateButtons();
  }

  /** Space during retiming: the next event happens now. */
  private retimeNext(): void {
    const r = this.retiming;
    if (!r || r.waiting || r.ending) return;
    if (!this.playing) {
      this.playing = true;
      this.updateButtons();
    }
    const e = r.queue[r.next++];
    r.waiting = true;
    this.client.press(e.action, e.x, e.y, true, this.edits.revision, Math.round(this.currT / this.dt));
    if (r.next >= r.queue.length) r.ending = true;
    this.showRetimeStatus();
  }

  /** The timeline during retiming: the retimed events, then the rest at their old times. */
  private retimeView(): MotionEvent[] {
    const r = this.retiming!;
    return [...r.retimed, ...r.queue.slice(r.next)].sort((a, b) => a.t - b.t);
  }

  private endRetime(): void {
    const r = this.retiming;
    if (!r) return;
    if (r.waiting) {
      r.ending = true;
      return;
    }
    this.retiming = null;
    const done = r.retimed.length - r.fixed;
    // Events the run ended before: kept, after the last retimed one (the order never changes).
    let last = r.retimed.length ? r.retimed[r.retimed.length - 1].t : 0;
    const rest = r.queue.slice(done).map((e) => {
      last = Math.max(last, e.t);
      return { ...e, t: last };
    });
    const events = [...copyEvents(r.retimed), ...rest];
    this.edit(events, 'retime the events');
    this.showRetimeStatus();
    this.say(rest.length
      ? `Retimed ${done} of ${r.queue.length} events; the run ended before the other ${rest.length} (kept after the last one). Undo (Ctrl+Z) restores the old timing.`
      : `Retimed all ${done} events. Undo (Ctrl+Z) restores the old timing.`);
  }

  private cancelRetime(): void {
    const r = this.retiming;
    if (!r) return;
    this.retiming = null;
    this.playing = false;
    this.apply(this.edits.events, this.edits.bump(), { select: -1, armed: false });
    this.sendSeek(0);
    this.showRetimeStatus();
    this.say('Retiming cancelled: the events keep their old times.');
    this.updateButtons();
  }

  private showRetimeStatus(): void {
    const r = this.retiming;
    const s = this.el.retimeStatus;
    s.hidden = !r;
    this.el.retime.classList.toggle('active', !!r);
    this.el.retime.setAttribute('aria-pressed', String(!!r));
    this.el.retime.querySelector('.btn-text')!.textContent = r ? 'Stop retiming' : 'Retime';
    document.body.classList.toggle('retiming', !!r);
    if (!r) return;
    const next = r.queue[r.next];
    s.textContent = next
      ? `Retiming · Space = ${this.label(next)} (${r.next + 1}/${r.queue.length}) · Esc cancels`
      : 'Retiming · all events placed';
  }

  // ------------------------------------------------------------------ timing optimization

  private async optimize(): Promise<void> {
    if (!this.ready || this.fatal || this.optimizing || this.retiming) return;
    const i = this.selected;
    const e = this.events[i];
    if (!e) {
      this.say('Select the event to optimize on the timeline first.');
      this.el.optResult.textContent = 'Select an event on the timeline, then optimize its time.';
      return;
    }
    const samples = Number(this.el.optSamples.value);
    const range = Number(this.el.optRange.value);
    let plan;
    try {
      plan = planTiming(this.events, i, this.dt, range, samples);
    } catch (err) {
      this.showError(`Optimize timing: ${errText(err)}`, false);
      return;
    }
    const events = copyEvents(this.events);
    const rev = this.edits.revision;
    this.optimizing = true;
    this.playing = false;
    this.updateButtons();
    const total = plan.valid.filter(Boolean).length;
    this.el.optProgressRow.hidden = false;
    this.el.optProgress.value = 0;
    this.el.optProgressText.textContent = `0 / ${total}`;
    this.el.optResult.classList.remove('muted');
    this.el.optResult.textContent = `Sampling ${this.label(e)} at ${plan.times.length} times in ${e.t.toFixed(3)} ± ${range} s on ${Math.min(this.pool.size, total)} worker${this.pool.size === 1 ? '' : 's'}…`;
    const curve = plan.times.map((t) => ({ t, cost: null as number | null }));
    this.timeline.setCurve(curve, undefined, i);
    const t0 = performance.now();
    try {
      const start = await this.client.stateBefore(firstAffectedStep(plan, events, this.dt));
      const costs = await this.pool.run(
        {
          sceneId: this.bundle!.scene.id, modelsBase: this.modelsBase, events, eventIndex: i, start,
          durationSteps: this.durationSteps, times: plan.times.map((t, k) => (plan.valid[k] ? t : null)),
        },
        (done, n, k, cost) => {
          this.el.optProgress.value = done / n;
          this.el.optProgressText.textContent = `${done} / ${n}`;
          curve[k].cost = cost;
          this.timeline.setCurve(curve, undefined, i);
        },
      );
      const wall = (performance.now() - t0) / 1000;
      if (this.edits.revision !== rev) {
        this.el.optResult.textContent = 'The take changed while optimizing: the result was discarded.';
        this.timeline.setCurve(null);
        return;
      }
      const result = pickBest(plan, costs, e.t);
      this.timeline.setCurve(result.samples, result.best?.t, i);
      const prevCost = result.previous.cost;
      if (!result.best) {
        this.el.optResult.textContent = `No sample reached the water (${wall.toFixed(2)} s): try a wider range.`;
        return;
      }
      const fmt = (c: number | null) => (c === null ? 'none' : c.toFixed(4));
      if (result.best.t === e.t) {
        this.el.optResult.textContent = `${this.label(e)} is already at its best time, ${e.t.toFixed(3)} s (cost ${fmt(prevCost)}). ${total} samples in ${wall.toFixed(2)} s.`;
        this.say('Optimization done: the current timing is the best sampled.');
        return;
      }
      const moved = copyEvents(events);
      moved[i] = { ...e, t: result.best.t };
      this.edit(moved, `optimize ${this.label(e)}’s time`, { ghost: true, keepCurve: true, select: i, armed: true });
      this.el.optResult.textContent =
        `Moved ${this.label(e)} ${e.t.toFixed(3)} → ${result.best.t.toFixed(3)} s: cost ${fmt(prevCost)} → ${fmt(result.best.cost)}. ` +
        `${total} samples in ${wall.toFixed(2)} s. The ghost shows the take before.`;
      this.say('Optimization done: the event moved to the cheapest sample (undo restores it).');
      this.sendSeek(0);
      this.playing = true;
    } catch (err) {
      if (err instanceof CancelledError) {
        this.el.optResult.textContent = 'Optimization cancelled; the take is unchanged.';
        this.timeline.setCurve(null);
      } else this.showError(`Optimize timing: ${errText(err)}`, false);
    } finally {
      this.optimizing = false;
      this.el.optProgressRow.hidden = true;
      this.updateButtons();
    }
  }

  // ------------------------------------------------------------------ selection and display

  private select(i: number, armed: boolean): void {
    if (this.retiming) return;
    this.selected = i >= 0 && i < this.events.length ? i : -1;
    this.armed = this.selected >= 0 && armed;
    this.timeline.setSelected(this.selected, this.armed);
    this.palette.select(this.events[this.selected], this.armed);
    this.showEventDetail();
    this.updateButtons();
  }

  private setEvents(events: MotionEvent[], selected: number, armed: boolean): void {
    this.events = copyEvents(events);
    this.selected = selected >= 0 && selected < events.length ? selected : -1;
    this.armed = this.selected >= 0 && armed;
    this.timeline.setEvents(events, this.selected, this.armed);
    this.palette.select(this.events[this.selected], this.armed);
    this.showEventDetail();
    this.el.exportTake.disabled = events.length === 0;
    this.el.share.disabled = events.length === 0;
  }

  private currentMotion(): Motion {
    const events = this.retiming ? this.retiming.before : this.events;
    return { scene: this.bundle?.scene.id ?? '', name: this.takeName, events: copyEvents(events), duration: this.motionDuration };
  }

  private showTakeState(): void {
    const el = this.el;
    el.stateHash.textContent = this.takeHash ?? '';
    const v = this.verdict;
    const box = el.verdict;
    const sport = this.bundle ? sportOf(this.bundle) : undefined;
    if (!sport) {
      box.hidden = true;
      return;
    }
    box.hidden = false;
    box.replaceChildren();
    if (!this.takeHash) {
      box.dataset.code = '';
      box.className = 'verdict pending';
      const s = document.createElement('span');
      s.className = 'verdict-note';
      s.textContent = this.retiming ? 'retiming…' : 'live take — the judge scores it when the run ends';
      box.appendChild(s);
      return;
    }
    if (!v) {
      box.dataset.code = '';
      box.className = 'verdict none';
      const s = document.createElement('span');
      s.className = 'verdict-note';
      s.textContent = this.events.length ? sport.noVerdict : 'empty take: press the palette\'s buttons';
      box.appendChild(s);
      return;
    }
    const view = sport.view(v);
    box.dataset.code = v.code;
    box.className = 'verdict' + (view.good ? ' good' : '');
    const code = document.createElement('span');
    code.className = 'verdict-code';
    code.textContent = v.code;
    const name = document.createElement('span');
    name.className = 'verdict-name';
    name.textContent = v.name;
    const detail = document.createElement('span');
    detail.className = 'verdict-detail';
    detail.textContent = view.details.join(' · ');
    box.append(code, sep(), name, sep(), detail);
    box.title = v.summary;
  }

  private showMetrics(): void {
    const m = this.metrics;
    const el = this.el;
    if (!m || m.firstTouch === undefined) {
      el.entryCost.textContent = this.bundle?.scene.water ? '—' : 'n/a';
      el.entryDetail.textContent = '';
      el.entryCost.classList.remove('live');
      return;
    }
    el.entryCost.textContent = `${m.cost.toFixed(3)} rad·s`;
    el.entryCost.classList.toggle('live', m.submerged === undefined);
    const parts = [];
    if (m.meanAngleDeg !== undefined) parts.push(`mean ${m.meanAngleDeg.toFixed(1)}°`);
    if (m.angleAtTouchDeg !== undefined) parts.push(`at touch ${m.angleAtTouchDeg.toFixed(1)}°`);
    if (m.submerged === undefined) parts.push('entering…');
    el.entryDetail.textContent = parts.join(' · ');
  }

  private showEventDetail(): void {
    const e = this.events[this.selected];
    const d = this.el.eventDetail;
    d.replaceChildren();
    if (!e || this.retiming) {
      d.textContent = this.retiming
        ? 'Press Space when each event should happen; the grey markers are still waiting.'
        : this.events.length
          ? `${this.events.length} event${this.events.length === 1 ? '' : 's'}. Click a marker to select it; drag it to retime it; drag elsewhere to scrub.`
          : 'No events yet. Each palette press leaves a marker here.';
      d.classList.add('muted');
      return;
    }
    d.classList.remove('muted');
    const a = this.bundle?.palette.action(e.action);
    const strong = document.createElement('strong');
    strong.textContent = a?.label ?? e.action;
    const hint = document.createElement('span');
    hint.className = 'hint';
    hint.textContent = this.armed
      ? 'Press inside its button (red cross-hairs) to change x, y · drag the marker to retime · Del deletes · Esc deselects'
      : 'Click its marker to edit it (or Shift+press in its button)';
    d.append(strong, ` at ${e.t.toFixed(3)} s · x ${e.x.toFixed(2)} (${a?.x.label ?? 'x'}) · y ${e.y.toFixed(2)} (${a?.y.label ?? 'y'})`, hint);
  }

  private updateButtons(): void {
    const el = this.el;
    const can = this.ready && !this.fatal;
    el.play.disabled = !can;
    el.reset.disabled = !can;
    el.clear.disabled = !can || this.events.length === 0 || !!this.retiming;
    el.retime.disabled = !can || this.optimizing;
    el.undo.disabled = !can || (this.edits.undoDepth === 0 && !this.retiming);
    el.redo.disabled = !can || this.edits.redoDepth === 0 || !!this.retiming;
    el.del.disabled = !can || this.selected < 0 || !!this.retiming;
    el.optimize.disabled = !can || this.selected < 0 || this.optimizing || !!this.retiming;
    el.undo.title = this.edits.undoLabel ? `Undo: ${this.edits.undoLabel} (Ctrl+Z)` : 'Undo (Ctrl+Z)';
    el.redo.title = this.edits.redoLabel ? `Redo: ${this.edits.redoLabel} (Ctrl+Shift+Z)` : 'Redo (Ctrl+Shift+Z or Ctrl+Y)';
    el.play.classList.toggle('playing', this.playing);
    el.play.setAttribute('aria-pressed', String(this.playing));
    el.play.querySelector('.btn-text')!.textContent = this.playing ? 'Pause' : this.finished ? 'Replay' : 'Play';
    el.play.querySelector('.btn-icon')!.textContent = this.playing ? '❚❚' : this.finished ? '↻' : '▶';
    this.palette.setEnabled(can);
    this.timeline.setEnabled(can);
    el.ghostLegend.hidden = !(this.ghostSteps > 0 && el.ghostToggle.checked && this.view);
    document.body.dataset.state = !this.ready ? 'loading' : this.finished ? 'finished' : this.playing ? 'playing' : 'paused';
  }

  // ------------------------------------------------------------------ files, links, autosave

  private exportTake(): void {
    const text = serializeMotion(this.currentMotion());
    const url = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
    const a = document.createElement('a');
    a.href = url;
    a.download = `${this.takeName.replace(/[^a-z0-9]+/gi, '-').replace(/^-|-$/g, '').toLowerCase() || 'take'}.json`;
    a.click();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
    this.say(`Saved “${this.takeName}” as ${a.download}.`);
  }

  private async importTake(file: File): Promise<void> {
    try {
      if (file.size > MAX_MOTION_BYTES) throw new ModelError(file.name, '', `the file is ${(file.size / 1024).toFixed(0)} KiB, larger than ${MAX_MOTION_BYTES / 1024} KiB: not a motion file`);
      const motion = parseMotion(file.name, await file.text());
      this.restoredNote = `Opened “${motion.name}” from ${file.name}.`;
      await this.loadScene(motion.scene, motion, file.name, false, -1);
    } catch (err) {
      this.showError(`Could not open ${file.name}: ${errText(err)}. Your motion is unchanged.`, false);
    }
  }

  private openLink(href: string): void {
    let motion: Motion | undefined;
    try {
      motion = motionFromLink(href);
    } catch (err) {
      this.showError(`Could not open that link: ${errText(err)}. Your motion is unchanged.`, false);
      return;
    }
    if (!motion) return;
    this.dropFragment();
    this.restoredNote = `Opened “${motion.name}” from the share link.`;
    void this.loadScene(motion.scene, motion, 'share link', false, -1);
  }

  /** The motion is now the page's own: the address no longer carries it (a reload keeps edits). */
  private dropFragment(): void {
    try {
      history.replaceState(history.state, '', location.pathname + location.search);
    } catch {
      /* not allowed here: harmless */
    }
  }

  private share(): void {
    const panel = this.el.sharePanel;
    if (!panel.hidden) {
      this.showShare(false);
      return;
    }
    const link = motionToLink(this.currentMotion(), location.href);
    this.el.shareLink.value = link;
    this.showShare(true);
    this.el.shareLink.focus();
    this.el.shareLink.select();
    void this.copyLink();
  }

  private async copyLink(): Promise<void> {
    const link = this.el.shareLink.value;
    try {
      await navigator.clipboard.writeText(link);
      this.el.shareStatus.textContent = `copied · ${link.length} characters`;
      this.say('Share link copied to the clipboard.');
    } catch {
      this.el.shareStatus.textContent = 'select it and copy (Ctrl+C)';
      this.say('The clipboard is not available here: copy the link from the field.');
    }
  }

  private showShare(show: boolean): void {
    this.el.sharePanel.hidden = !show;
    this.el.share.setAttribute('aria-expanded', String(show));
  }

  private showGallery(show: boolean): void {
    this.el.gallery.hidden = !show;
    this.el.galleryBtn.setAttribute('aria-expanded', String(show));
    this.el.galleryBtn.classList.toggle('active', show);
    if (show) this.gallery.focusFirst();
  }

  private scheduleAutosave(): void {
    clearTimeout(this.autosaveTimer);
    this.autosaveTimer = window.setTimeout(() => this.autosave(), AUTOSAVE_DELAY_MS);
  }

  private autosave(): void {
    clearTimeout(this.autosaveTimer);
    if (!this.ready || !this.bundle) return;
    try {
      localStorage.setItem(AUTOSAVE_KEY, JSON.stringify({ savedAt: Date.now(), motion: serializeMotion(this.currentMotion()) }));
    } catch {
      /* storage full or disabled: nothing to do but carry on */
    }
  }

  private readAutosave(): { motion: Motion; savedAt?: number } | null {
    let raw: string | null = null;
    try {
      raw = localStorage.getItem(AUTOSAVE_KEY);
    } catch {
      return null;
    }
    if (!raw) return null;
    try {
      const doc = JSON.parse(raw) as { savedAt?: unknown; motion?: unknown };
      if (typeof doc.motion !== 'string') throw new Error('no motion in it');
      const motion = parseMotion('the motion saved in this browser', doc.motion);
      return { motion, savedAt: typeof doc.savedAt === 'number' ? doc.savedAt : undefined };
    } catch (err) {
      this.showError(`The motion saved in this browser could not be restored (${errText(err)}); starting with an empty take.`, false);
      return null;
    }
  }

  /** After a wasm abort: a fresh worker, the same take. */
  private restartSimulation(): void {
    if (!this.bundle) return;
    const take = this.currentMotion();
    this.client.restart();
    this.prev = this.curr = this.gPrev = this.gCurr = null;
    void this.loadScene(take.scene, take, 'the current take', false, this.presetIndex);
  }

  private cancelModes(): void {
    if (this.retiming) {
      this.retiming = null;
      this.showRetimeStatus();
    }
    if (this.optimizing) this.pool.cancel();
  }

  // ------------------------------------------------------------------ wiring

  private wire(): void {
    const el = this.el;
    el.play.addEventListener('click', () => this.togglePlay());
    el.reset.addEventListener('click', () => this.reset());
    el.retime.addEventListener('click', () => this.toggleRetime());
    el.undo.addEventListener('click', () => this.undo());
    el.redo.addEventListener('click', () => this.redo());
    el.clear.addEventListener('click', () => this.clearTake());
    el.del.addEventListener('click', () => this.deleteSelected());
    el.optimize.addEventListener('click', () => void this.optimize());
    el.optCancel.addEventListener('click', () => this.pool.cancel());
    el.ghostToggle.addEventListener('change', () => {
      this.posesStale = true;
      this.updateButtons();
    });
    el.speed.replaceChildren(...SPEEDS.map((s) => option(String(s), s === 1 ? '1× real time' : `${s}×`)));
    el.speed.value = '1';
    el.speed.addEventListener('change', () => this.setSpeed(Number(el.speed.value)));
    el.optSamples.value = String(DEFAULT_SAMPLES);
    el.optRange.value = String(DEFAULT_RANGE);
    el.scenes.addEventListener('change', () => {
      if (!this.index) return;
      this.el.motions.value = '';
      void this.loadScene(el.scenes.value, undefined, undefined, false, -1);
    });
    el.motions.addEventListener('change', () => {
      const v = el.motions.value;
      if (!this.index) return;
      if (v === '') {
        void this.loadScene(this.bundle?.scene.id ?? this.index.scenes[0].id, undefined, undefined, false, -1);
        return;
      }
      this.choosePreset(Number(v));
    });
    el.galleryBtn.addEventListener('click', () => this.showGallery(el.gallery.hidden !== false));
    el.exportTake.addEventListener('click', () => this.exportTake());
    el.importTake.addEventListener('change', () => {
      const f = el.importTake.files?.[0];
      if (f) void this.importTake(f);
      el.importTake.value = '';
    });
    el.share.addEventListener('click', () => this.share());
    el.shareCopy.addEventListener('click', () => void this.copyLink());
    el.errorDismiss.addEventListener('click', () => this.hideError());
    el.errorAction.addEventListener('click', () => {
      this.hideError();
      this.restartSimulation();
    });
    window.addEventListener('hashchange', () => {
      if (location.hash.includes('motion=')) this.openLink(location.href);
    });
    window.addEventListener('pagehide', () => this.autosave());
    document.addEventListener('visibilitychange', () => {
      if (document.visibilityState === 'hidden') this.autosave();
    });

    // Drop a motion file anywhere on the page.
    let dragDepth = 0;
    const hasFiles = (ev: DragEvent) => Array.from(ev.dataTransfer?.types ?? []).includes('Files');
    window.addEventListener('dragenter', (ev) => {
      if (!hasFiles(ev)) return;
      ev.preventDefault();
      dragDepth++;
      el.dropOverlay.hidden = false;
    });
    window.addEventListener('dragover', (ev) => {
      if (!hasFiles(ev)) return;
      ev.preventDefault();
      if (ev.dataTransfer) ev.dataTransfer.dropEffect = 'copy';
    });
    window.addEventListener('dragleave', () => {
      dragDepth = Math.max(0, dragDepth - 1);
      if (dragDepth === 0) el.dropOverlay.hidden = true;
    });
    window.addEventListener('drop', (ev) => {
      ev.preventDefault();
      dragDepth = 0;
      el.dropOverlay.hidden = true;
      const f = ev.dataTransfer?.files?.[0];
      if (f) void this.importTake(f);
    });

    document.addEventListener('pointerdown', (ev) => {
      const t = ev.target as Node;
      if (!el.sharePanel.hidden && !el.sharePanel.contains(t) && !el.share.contains(t)) this.showShare(false);
    });

    window.addEventListener('keydown', (ev) => {
      const t = ev.target as HTMLElement | null;
      // Text fields keep their keys; checkboxes and buttons do not.
      const typing = !!t && (t.tagName === 'SELECT' || t.tagName === 'TEXTAREA' ||
        (t.tagName === 'INPUT' && !['checkbox', 'radio', 'button', 'file', 'range'].includes((t as HTMLInputElement).type)));
      const mod = ev.ctrlKey || ev.metaKey;
      const key = ev.key.toLowerCase();
      if (mod && !ev.altKey && !typing) {
        if (key === 'z' && !ev.shiftKey) {
          ev.preventDefault();
          this.undo();
        } else if ((key === 'z' && ev.shiftKey) || key === 'y') {
          ev.preventDefault();
          this.redo();
        }
        return;
      }
      if (ev.key === 'Escape') {
        if (this.retiming) this.cancelRetime();
        else if (this.optimizing) this.pool.cancel();
        else if (!el.gallery.hidden) this.showGallery(false);
        else if (!el.sharePanel.hidden) this.showShare(false);
        else this.select(-1, false);
        return;
      }
      if (typing || ev.ctrlKey || ev.metaKey || ev.altKey) return;
      if (ev.code === 'Space' || ev.key === ' ') {
        ev.preventDefault();
        if (this.retiming) this.retimeNext();
        else this.togglePlay();
      } else if (key === 'r') {
        ev.preventDefault();
        this.reset();
      } else if (key === 't') {
        ev.preventDefault();
        this.toggleRetime();
      } else if (key === 'o') {
        ev.preventDefault();
        void this.optimize();
      } else if (key === 'g') {
        ev.preventDefault();
        this.showGallery(el.gallery.hidden !== false);
      } else if (ev.key === 'Delete' || ev.key === 'Backspace') {
        ev.preventDefault();
        this.deleteSelected();
      } else if (ev.key >= '1' && ev.key <= '4') {
        ev.preventDefault();
        this.setSpeed(SPEEDS[Number(ev.key) - 1]);
      }
    });
  }

  // ------------------------------------------------------------------ status and errors

  private say(text: string): void {
    this.el.message.textContent = text;
    this.el.message.title = text;
  }

  private viewMessage(text: string | null): void {
    this.el.viewMessage.hidden = text === null;
    this.el.viewMessage.textContent = text ?? '';
  }

  private showError(message: string, fatal: boolean): void {
    this.lastError = message;
    if (fatal) {
      this.fatal = true;
      this.playing = false;
    }
    this.el.errorText.textContent = message;
    this.el.errorAction.hidden = !fatal;
    this.el.errorBanner.hidden = false;
    try {
      this.updateButtons();
    } catch {
      /* during construction */
    }
  }

  private hideError(): void {
    this.el.errorBanner.hidden = true;
  }

  // ------------------------------------------------------------------ test hook

  testInfo(): TestInfo {
    // eslint-disable-next-line @typescript-eslint/no-this-alias
    const app = this;
    const proj = (ghost: boolean, name: string) => {
      const v = app.view;
      if (!v) return null;
      const i = v.segments.findIndex((s) => s.userData.segment === name);
      if (i < 0) return null;
      const p = ghost ? v.projectGhost(i) : v.project(i);
      const r = v.canvas.getBoundingClientRect();
      return { x: r.left + p.x, y: r.top + p.y, visible: p.visible };
    };
    return Object.freeze({
      get ready() { return app.ready; },
      get time() { return app.currT; },
      get events() { return copyEvents(app.events); },
      get finishedHash() { return app.finalHash; },
      get takeHash() { return app.takeHash; },
      get takeCost() { return app.takeCost; },
      get verdictCode() { return app.verdict?.code ?? null; },
      get takeSteps() { return app.takeSteps; },
      get framesRendered() { return app.view?.framesRendered ?? 0; },
      get framesReceived() { return app.framesReceived; },
      get segmentCount() { return app.view ? app.view.scene.children.filter((c) => c.userData.segment !== undefined).length : 0; },
      get playing() { return app.playing; },
      get speed() { return app.speed; },
      get metrics() { return app.metrics ? { ...app.metrics } : null; },
      get lastError() { return app.lastError; },
      get undoDepth() { return app.edits.undoDepth; },
      get redoDepth() { return app.edits.redoDepth; },
      get retiming() { return app.retiming !== null; },
      get optimizing() { return app.optimizing; },
      get ghostSteps() { return app.ghostSteps; },
      get ghostVisible() { return app.view?.ghostVisible ?? false; },
      get selected() { return app.selected; },
      get poolSize() { return app.pool.size; },
      get busy() { return app.takeHash === null && app.retiming === null; },
      segmentNames: () => app.view?.segments.map((s) => String(s.userData.segment)) ?? [],
      project: (name: string) => proj(false, name),
      projectGhost: (name: string) => proj(true, name),
    });
  }
}

function option(value: string, label: string): HTMLOptionElement {
  const o = document.createElement('option');
  o.value = value;
  o.textContent = label;
  return o;
}

function sep(): HTMLElement {
  const s = document.createElement('span');
  s.className = 'verdict-sep';
  s.textContent = '·';
  return s;
}

function sameEvents(a: readonly MotionEvent[], b: readonly MotionEvent[]): boolean {
  return a.length === b.length && a.every((e, i) => e.t === b[i].t && e.action === b[i].action && e.x === b[i].x && e.y === b[i].y);
}

function firstDiff(a: readonly MotionEvent[], b: readonly MotionEvent[]): number {
  const n = Math.min(a.length, b.length);
  for (let i = 0; i < n; i++) if (a[i].t !== b[i].t || a[i].action !== b[i].action || a[i].x !== b[i].x || a[i].y !== b[i].y) return i;
  return n;
}

function errText(err: unknown): string {
  return err instanceof Error ? err.message : String(err);
}
