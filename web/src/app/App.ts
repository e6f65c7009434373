// The page: composes the simulation worker (SimClient), the 3D view, the palette, the timeline,
// the gallery and the app's parts, and routes the worker's messages between them:
//   TakeEdits          the take's one event list, its revisions and undo;
//   PlaybackClock      wall time x speed -> steps; FrameInterpolator: the view between two frames;
//   Modes, RetimeRun   normal / retime / optimize and their transitions; TimingOptimizer: optimize mode;
//   Persistence        files, share links, autosave;  Shortcuts: the key table and its legend;
//   PageView           the page's own elements.
// The worker holds the take (every edit resimulates it to the end from its nearest saved state, as
// fast as it can); the page moves a playhead through it. Editing (paper section 3.2): every change
// of the events is one entry of the undo history. A press while playing cuts the take at the
// playhead and goes on live; a press while paused inserts the event at the playhead.
import { loadIndex, loadSceneBundle, type ModelIndex, type SceneBundle } from '../model/bundle';
import { parseMotion, type Motion, type MotionEvent } from '../model/motion';
import { fetchReader } from '../model/readers';
import { sportById, sportOf } from '../sports';
import type { Verdict } from '../sports/sport';
import type { EntryMetrics } from '../sim/SimCore';
import { SceneView, WebGLUnavailableError } from '../render/SceneView';
import { Gallery } from '../ui/Gallery';
import { Palette } from '../ui/Palette';
import { Timeline } from '../ui/Timeline';
import type { FromWorker, TakeMsg } from '../worker/protocol';
import { FrameInterpolator } from './FrameInterpolator';
import { Modes } from './Modes';
import { OptimizerPool } from './OptimizerPool';
import { option, PageView } from './PageView';
import { MotionFiles } from './MotionFiles';
import { Autosave, dropFragment, errText, startMotion } from './Persistence';
import { PlaybackClock, SPEEDS } from './PlaybackClock';
import { RetimeRun } from './RetimeRun';
import { handleKey, renderLegend, type Command } from './Shortcuts';
import { SimClient } from './SimClient';
import { copyEvents, TakeEdits } from './TakeEdits';
import type { TestInfo } from './TestInfo';
import { TimingOptimizer } from './TimingOptimizer';

export { SPEEDS } from './PlaybackClock';
export { AUTOSAVE_KEY } from './Persistence';
export type { TestInfo } from './TestInfo';
const MAX_HISTORY = 200;
type EditOpts = { ghost?: boolean; keepCurve?: boolean; select?: number; armed?: boolean };

export class App {
  private readonly page = new PageView();
  private readonly el = this.page.el;
  private client: SimClient;
  private pool = new OptimizerPool();
  private view: SceneView | null = null;
  private palette: Palette;
  private timeline: Timeline;
  private gallery: Gallery;
  private index?: ModelIndex;
  private bundle?: SceneBundle;
  private modelsBase: string;

  // The transport: whether the simulation can be used, and the playhead's state.
  private ready = false;
  private fatal = false;
  private workerHasSim = false;
  private playing = false;
  private autoplay = false;
  /** The playhead is at the end of a finished take. */
  private finished = false;
  private durationSteps = 0;
  private takeSteps = 0;

  // The take: its events (the one list, in `edits`), the selection, what is known of its result.
  private readonly edits = new TakeEdits(MAX_HISTORY);
  private selected = -1;
  /** The selection was made on the timeline: a press in its button changes its parameters. */
  private armed = false;
  private finalHash: string | null = null;
  private takeHash: string | null = null;
  private takeCost: number | null = null;
  private verdict: Verdict | null = null;
  private metrics: EntryMetrics | null = null;
  private ghostSteps = 0;
  private takeName = 'untitled take';
  private motionDuration: number | undefined;
  private presetIndex = -1;
  private pendingTake: { name: string; duration?: number; preset: number } | null = null;
  private motionChoice = '';
  private restoredNote: string | null = null;
  private lastError: string | null = null;

  private readonly modes = new Modes();
  private readonly optimizer: TimingOptimizer;
  private readonly clock = new PlaybackClock();
  private readonly frames: FrameInterpolator;
  private readonly autosave = new Autosave(() => localStorage, () => (this.ready && this.bundle ? this.currentMotion() : null));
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
    this.frames = new FrameInterpolator(this.client);
    try {
      this.view = new SceneView(el.viewport, (lost) => {
        this.page.viewMessage(lost ? 'The 3D view lost its WebGL context. It will come back when the browser restores it; the simulation keeps running.' : null);
      });
    } catch (err) {
      const why = err instanceof WebGLUnavailableError ? err.message : String(err);
      this.page.viewMessage(`3D view unavailable: WebGL could not start (${why}). The simulation, palette and timeline still work.`);
    }
    this.palette = new Palette(el.palette, (a, x, y, shift) => this.press(a, x, y, shift), () => this.page.say('Wait for the simulation to be ready.'));
    this.timeline = new Timeline(el.timeline, { select: (i) => this.select(i, true), move: (i, t) => this.moveEvent(i, t), scrub: (t, done) => this.scrub(t, done) });
    this.gallery = new Gallery(el.gallery, (i) => {
      this.showGallery(false);
      this.choosePreset(i);
    }, () => this.showGallery(false));
    this.optimizer = new TimingOptimizer(this.optimizeHost(), this.modes, this.pool, this.client, this.timeline, this.page);
    this.wire();
    requestAnimationFrame((t) => this.tick(t));
  }

  /** The events on screen: the take's, or during a retiming run the run's. */
  private get events(): readonly MotionEvent[] {
    return this.modes.retime?.events ?? this.edits.list;
  }

  private get dt(): number {
    return this.clock.dt;
  }

  // ------------------------------------------------------------------ start-up and loading

  async start(): Promise<void> {
    this.page.say('Loading models…');
    try {
      this.index = await loadIndex(fetchReader(this.modelsBase));
    } catch (err) {
      this.showError(`Could not load the model index: ${errText(err)}`, false);
      return;
    }
    this.el.scenes.replaceChildren(...this.index.scenes.map((s) => option(s.id, `${s.name} (${s.sport})`)));
    this.el.motions.replaceChildren(option('', 'New take (empty)'),
      ...this.index.motions.map((mo, i) => option(String(i), mo.code ? `${mo.code} — ${mo.name}` : mo.name)));
    const sportOfScene = new Map(this.index.scenes.map((s) => [s.id, s.sport]));
    const sceneName = new Map(this.index.scenes.map((s) => [s.id, s.name]));
    this.gallery.build(this.index.motions.map((mo, i) => ({ index: i, file: mo.file, code: mo.code, name: mo.name, scene: mo.scene, sceneName: sceneName.get(mo.scene) })),
      (e) => (e.code ? sportById(sportOfScene.get(e.scene) ?? '')?.readCode(e.code) : undefined));
    const open = startMotion(location.href, this.autosave);
    for (const message of open.errors) this.showError(message, false);
    if (open.fromLink) dropFragment();
    this.restoredNote = open.note ?? null;
    await this.loadScene(open.motion?.scene ?? this.index.scenes[0].id, open.motion, open.source, false, -1);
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
    this.page.say('Starting the simulation…');
    this.client.load(sceneId, this.modelsBase, motion, source, this.edits.bump());
  }

  private async loadMotionFile(file: string, autoplay: boolean, preset: number): Promise<void> {
    try {
      const motion = parseMotion(file, await fetchReader(this.modelsBase)(file));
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
        this.ready = this.workerHasSim = true;
        this.fatal = false;
        this.clock.dt = msg.dt;
        this.durationSteps = msg.durationSteps;
        this.timeline.setDuration(msg.durationSteps * msg.dt, msg.dt);
        this.timeline.setCurve(null);
        this.ghostSteps = 0;
        this.finished = false;
        this.finalHash = null;
        this.edits.load(msg.events);
        this.show(-1, false);
        if (this.pendingTake) {
          this.takeName = this.pendingTake.name;
          this.motionDuration = this.pendingTake.duration;
          this.presetIndex = this.pendingTake.preset;
          this.page.showTakeName(this.takeName);
          this.pendingTake = null;
        }
        this.gallery.mark(this.presetIndex);
        this.motionChoice = this.el.motions.value = this.presetIndex >= 0 ? String(this.presetIndex) : '';
        this.page.hideError();
        this.playing = this.autoplay;
        this.autoplay = false;
        this.page.say(this.restoredNote ?? (this.playing ? 'Playing.' : 'Ready. Press Play (Space) to run; press palette buttons to act at the playhead.'));
        this.restoredNote = null;
        this.autosave.schedule();
        this.updateButtons();
        break;
      case 'take':
        this.onTake(msg);
        break;
      case 'frame': {
        this.frames.receive(msg.poses, msg.ghost ?? null, msg.time, msg.cause !== 'step', performance.now());
        this.takeSteps = msg.takeSteps;
        this.timeline.setTakeEnd(msg.takeSteps * this.dt);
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
          this.endRetime();
        }
        if (was !== this.finished || msg.cause !== 'step') this.updateButtons();
        break;
      }
      case 'events': {
        // A live press came back: the take is cut there and goes on live.
        if (msg.rev !== this.edits.revision) break;
        this.clearResult();
        const run = this.modes.retime;
        if (run) {
          run.pressed(msg.events);
          this.show(-1, false);
          if (run.complete) this.endRetime();
          else this.showRetimeStatus();
          break;
        }
        this.edits.accept(msg.rev, msg.events);
        this.show(msg.index, false);
        const a = this.bundle?.palette.action(msg.added.action);
        this.page.say(`Recorded “${a?.label ?? msg.added.action}” at ${msg.added.t.toFixed(3)} s (x ${msg.added.x.toFixed(2)}, y ${msg.added.y.toFixed(2)}) — going on live from there.`);
        this.autosave.schedule();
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
        this.endRetime();
        this.page.say(msg.blownUp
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
        if (msg.op2 === 'setAction') this.modes.retime?.refused();
        // A refused edit is withdrawn: the page shows the events the worker kept.
        if ((msg.op2 === 'setAction' || msg.op2 === 'setEvents') && this.edits.refuse(this.edits.revision) && !this.modes.retime) this.show(-1, false);
        this.showError(msg.message, msg.fatal);
        if (msg.fatal) this.workerHasSim = false;
        if (msg.kind === 'model' && !this.ready) {
          // The worker kept its previous simulation, if it had one: carry on with it.
          this.ready = this.workerHasSim;
          this.pendingTake = null;
          this.autoplay = false;
          this.restoredNote = null;
          this.el.motions.value = this.motionChoice;
          this.page.say(this.ready ? 'That motion could not be loaded; the previous take is still here.' : 'The scene could not be loaded.');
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
    const before = this.events;
    if (!this.edits.accept(msg.rev, msg.events)) return; // a newer edit is on its way
    this.takeHash = msg.stateHash;
    this.takeCost = msg.metrics.submerged !== undefined ? msg.metrics.cost : null;
    this.verdict = msg.verdict;
    this.ghostSteps = msg.ghostSteps;
    this.takeSteps = msg.steps;
    this.timeline.setTakeEnd(msg.steps * this.dt);
    // A paused press comes back here with the inserted event: select it.
    const sel = this.selected >= 0 && this.selected < msg.events.length ? this.selected : -1;
    const idx = firstDiff(before, msg.events);
    if (idx < Math.max(before.length, msg.events.length)) {
      this.show(idx < msg.events.length && msg.events.length > before.length ? idx : sel, this.armed && msg.events.length === before.length);
      this.autosave.schedule();
    }
    this.showTakeState();
    if (msg.blownUp) this.page.say(`The edited take blows up at ${(msg.steps * this.dt).toFixed(3)} s: ${msg.error ?? 'unstable simulation'}. Undo (Ctrl+Z) to go back.`);
    this.updateButtons();
  }

  // ------------------------------------------------------------------ frame loop

  private tick(now: number): void {
    requestAnimationFrame((t) => this.tick(t));
    const steps = this.clock.tick(now, this.playing && this.ready && !this.finished && !this.fatal, !this.client.inFlight);
    if (steps > 0) this.client.step(steps);
    const alpha = this.frames.alpha(now);
    if (this.view) {
      const showGhost = this.page.ghostOn && this.frames.hasGhost && this.ghostSteps > 0;
      this.view.setGhostVisible(showGhost);
      // Only re-posed (and so redrawn) when something moved; an idle paused view costs nothing.
      this.frames.pose(this.view, alpha, showGhost);
      this.view.render();
    }
    this.timeline.setTime(this.frames.shownTime(alpha));
    this.page.showTime(this.frames.time);
  }

  // ------------------------------------------------------------------ edits

  /** Makes `events` the take (one undoable edit) and resimulates it. */
  private edit(events: MotionEvent[], label: string, opts: EditOpts = {}): void {
    if (!this.ready || this.fatal) return;
    const r = this.edits.change(events, label);
    this.apply(r.rev, opts);
  }

  /** Shows the take's events and has the worker resimulate them as revision `rev`. */
  private apply(rev: number, opts: EditOpts = {}): void {
    const events = this.edits.list;
    if (!opts.keepCurve) this.timeline.setCurve(null);
    this.clearResult();
    const sel = opts.select ?? (this.selected < events.length ? this.selected : -1);
    this.show(sel, opts.armed ?? (this.armed && sel === this.selected));
    this.client.setEvents(copyEvents(events), rev, opts.ghost ?? false);
    this.autosave.schedule();
    this.updateButtons();
  }

  undo(): void {
    if (!this.ready || this.fatal) return;
    if (this.modes.retime) return this.cancelRetime();
    const r = this.edits.undo();
    if (!r) return this.page.say('Nothing to undo.');
    this.apply(r.rev);
    this.page.say(`Undid: ${r.label}.`);
  }

  redo(): void {
    if (!this.ready || this.fatal || this.modes.retime) return;
    const r = this.edits.redo();
    if (!r) return this.page.say('Nothing to redo.');
    this.apply(r.rev);
    this.page.say(`Redid: ${r.label}.`);
  }

  private label(e: MotionEvent | undefined): string {
    return e ? `“${this.bundle?.palette.action(e.action)?.label ?? e.action}”` : 'event';
  }

  private press(action: string, x: number, y: number, shift: boolean): void {
    if (!this.ready || this.fatal) return;
    if (this.modes.retime) return this.page.say('Retiming: press Space for the next event (Esc cancels).');
    const sel = this.events[this.selected];
    if ((this.armed || shift) && sel && sel.action === action) {
      // Offline adjustment of the selected event's two parameters.
      const events = copyEvents(this.events);
      events[this.selected] = { ...sel, x, y };
      this.edit(events, `change ${this.label(sel)}’s parameters`, { armed: this.armed });
      return this.page.say(`Changed ${this.label(sel)} at ${sel.t.toFixed(3)} s to x ${x.toFixed(2)}, y ${y.toFixed(2)}; resimulating.`);
    }
    if (shift) return this.page.say('Shift+press changes the selected event: first click its marker on the timeline, then press in its button.');
    if (this.finished) return this.page.say('The playhead is at the end of the take. Press R or drag the playhead back to record an action earlier.');
    const rev = this.edits.request(`record ${this.label({ action, t: 0, x, y })}`);
    this.timeline.setCurve(null);
    const t = this.frames.time;
    this.client.press(action, x, y, this.playing, rev, Math.round(t / this.dt));
    if (!this.playing) {
      this.takeHash = null;
      this.verdict = null;
      this.showTakeState();
      this.page.say(`Inserted ${this.label({ action, t, x, y })} at ${t.toFixed(3)} s (x ${x.toFixed(2)}, y ${y.toFixed(2)}); resimulating.`);
      this.selected = -1;
    }
  }

  private moveEvent(i: number, t: number): void {
    const e = this.events[i];
    if (!e || this.modes.retime) return this.show(this.selected, this.armed);
    const events = copyEvents(this.events);
    events[i] = { ...e, t };
    this.edit(events, `move ${this.label(e)} to ${t.toFixed(3)} s`, { select: i, armed: true });
    this.page.say(`Moved ${this.label(e)} from ${e.t.toFixed(3)} s to ${t.toFixed(3)} s; resimulating.`);
  }

  deleteSelected(): void {
    const e = this.events[this.selected];
    if (!e || this.modes.retime) return this.page.say('Select an event on the timeline first, then delete it.');
    const events = copyEvents(this.events);
    events.splice(this.selected, 1);
    this.edit(events, `delete ${this.label(e)}`, { select: -1, armed: false });
    this.page.say(`Deleted ${this.label(e)} at ${e.t.toFixed(3)} s. Undo (Ctrl+Z) brings it back.`);
  }

  clearTake(): void {
    if (!this.ready || this.events.length === 0) return;
    this.cancelModes();
    this.playing = false;
    this.edit([], 'clear all events', { select: -1, armed: false });
    this.sendSeek(0);
    this.page.say('All events removed (undo brings them back). Press palette buttons while playing or paused to record a new take.');
  }

  // ------------------------------------------------------------------ playback

  togglePlay(): void {
    if (!this.ready || this.fatal) return;
    if (this.finished) {
      this.sendSeek(0);
      this.finished = false;
      this.playing = true;
    } else this.playing = !this.playing;
    this.page.say(this.playing ? 'Playing.' : 'Paused.');
    this.updateButtons();
  }

  reset(): void {
    if (!this.ready) return;
    if (this.modes.retime) this.cancelRetime();
    this.playing = false;
    this.finished = false;
    this.finalHash = null;
    this.sendSeek(0);
    if (!this.fatal) this.page.hideError();
    this.page.say('Playhead at t = 0. The take is kept: Play replays it.');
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
    if (!this.ready || this.fatal || this.modes.retime) return;
    if (!this.wasPlayingBeforeScrub && this.playing) {
      this.wasPlayingBeforeScrub = true;
      this.playing = false;
    }
    const step = Math.max(0, Math.min(this.takeSteps, Math.round(t / this.dt)));
    this.sendSeek(step);
    if (done) {
      if (this.wasPlayingBeforeScrub) this.playing = true;
      this.wasPlayingBeforeScrub = false;
      this.page.say(`Playhead at ${(step * this.dt).toFixed(3)} s${step >= this.takeSteps && this.takeSteps > 0 ? ' (the end of the simulated take)' : ''}.`);
      this.updateButtons();
    }
  }

  setSpeed(s: number): void {
    if (!this.clock.setSpeed(s)) return;
    this.page.showSpeed(s);
    this.page.say(`Speed ${s === 1 ? 'real time' : `${s}× (slow motion)`}.`);
  }

  // ------------------------------------------------------------------ retime mode (paper section 3.2)

  toggleRetime(): void {
    if (this.modes.retime) return this.cancelRetime();
    if (!this.ready || this.fatal || !this.modes.can('retime')) return;
    const run = RetimeRun.start(this.events, this.dt);
    if (!run) return this.page.say('Nothing to retime: record some events after t = 0 first.');
    this.modes.startRetime(run);
    this.timeline.setCurve(null);
    this.takeHash = null;
    this.verdict = null;
    this.showTakeState();
    this.client.retime(run.startEvents);
    this.edits.bump();
    this.finished = false;
    this.playing = true;
    this.show(-1, false);
    this.showRetimeStatus();
    this.updateButtons();
  }

  /** Space during retiming: the next event happens now. */
  private retimeNext(run: RetimeRun): void {
    const e = run.press();
    if (!e) return;
    if (!this.playing) {
      this.playing = true;
      this.updateButtons();
    }
    this.client.press(e.action, e.x, e.y, true, this.edits.revision, Math.round(this.frames.time / this.dt));
    this.showRetimeStatus();
  }

  /** The replay ended or every event was placed: the retimed events become one edit. */
  private endRetime(): void {
    const run = this.modes.retime;
    if (!run || !run.end()) return;
    this.modes.finish('retime');
    const { events, done, rest } = run.result();
    this.edit(events, 'retime the events');
    this.showRetimeStatus();
    this.page.say(rest
      ? `Retimed ${done} of ${run.queue.length} events; the run ended before the other ${rest} (kept after the last one). Undo (Ctrl+Z) restores the old timing.`
      : `Retimed all ${done} events. Undo (Ctrl+Z) restores the old timing.`);
  }

  private cancelRetime(): void {
    if (!this.modes.finish('retime')) return;
    this.playing = false;
    this.apply(this.edits.bump(), { select: -1, armed: false });
    this.sendSeek(0);
    this.showRetimeStatus();
    this.page.say('Retiming cancelled: the events keep their old times.');
    this.updateButtons();
  }

  private showRetimeStatus(): void {
    this.page.showRetimeStatus(this.modes.retime, (e) => this.label(e));
  }

  /** A load or a clear ends any mode: a retiming run at once, an optimization when its workers stop. */
  private cancelModes(): void {
    if (this.modes.finish('retime')) this.showRetimeStatus();
    if (this.modes.optimizing) this.optimizer.cancel();
  }

  // ------------------------------------------------------------------ optimize mode

  private optimize(): void {
    if (this.ready && !this.fatal) void this.optimizer.run();
  }

  private optimizeHost() {
    // eslint-disable-next-line @typescript-eslint/no-this-alias
    const app = this;
    return {
      get dt() { return app.dt; },
      get durationSteps() { return app.durationSteps; },
      get sceneId() { return app.bundle!.scene.id; },
      get modelsBase() { return app.modelsBase; },
      get events() { return app.events; },
      get selected() { return app.selected; },
      revision: () => app.edits.revision,
      label: (e: MotionEvent) => app.label(e),
      say: (text: string) => app.page.say(text),
      showError: (message: string) => app.showError(message, false),
      began: () => {
        app.playing = false;
        app.updateButtons();
      },
      ended: () => app.updateButtons(),
      commit: (events: MotionEvent[], label: string, i: number) => {
        app.edit(events, label, { ghost: true, keepCurve: true, select: i, armed: true });
        app.sendSeek(0);
        app.playing = true;
      },
    };
  }

  // ------------------------------------------------------------------ selection and display

  private select(i: number, armed: boolean): void {
    if (this.modes.retime) return;
    this.selected = i >= 0 && i < this.events.length ? i : -1;
    this.armed = this.selected >= 0 && armed;
    this.timeline.setSelected(this.selected, this.armed);
    this.palette.select(this.events[this.selected], this.armed);
    this.showEventDetail();
    this.updateButtons();
  }

  /** Shows the events on screen (the take's, or the retiming run's) with this selection. */
  private show(selected: number, armed: boolean): void {
    const events = this.events;
    this.selected = selected >= 0 && selected < events.length ? selected : -1;
    this.armed = this.selected >= 0 && armed;
    this.timeline.setEvents(events, this.selected, this.armed);
    this.palette.select(events[this.selected], this.armed);
    this.showEventDetail();
    this.page.showEventCount(events.length);
  }

  /** The take changed: its hash, cost and verdict are not known until it is simulated again. */
  private clearResult(): void {
    this.takeHash = null;
    this.takeCost = null;
    this.verdict = null;
    this.showTakeState();
  }

  private currentMotion(): Motion {
    return { scene: this.bundle?.scene.id ?? '', name: this.takeName, events: copyEvents(this.edits.list), duration: this.motionDuration };
  }

  private showTakeState(): void {
    this.page.showTakeState(this.takeHash, this.verdict, this.bundle ? sportOf(this.bundle) : undefined, !!this.modes.retime, this.events.length);
  }

  private showMetrics(): void {
    this.page.showMetrics(this.metrics, !!this.bundle?.scene.water);
  }

  private showEventDetail(): void {
    const e = this.events[this.selected];
    this.page.showEventDetail(e, e && this.bundle?.palette.action(e.action), this.armed, !!this.modes.retime, this.events.length);
  }

  private updateButtons(): void {
    const can = this.ready && !this.fatal;
    this.page.showButtons({
      can, ready: this.ready, playing: this.playing, finished: this.finished, retiming: !!this.modes.retime,
      optimizing: this.modes.optimizing, selected: this.selected, eventCount: this.events.length,
      undoDepth: this.edits.undoDepth, redoDepth: this.edits.redoDepth, undoLabel: this.edits.undoLabel, redoLabel: this.edits.redoLabel,
      ghostShown: this.ghostSteps > 0 && this.page.ghostOn && !!this.view,
    });
    this.palette.setEnabled(can);
    this.timeline.setEnabled(can);
  }

  private showGallery(show: boolean): void {
    this.page.showGallery(show);
    if (show) this.gallery.focusFirst();
  }

  // ------------------------------------------------------------------ recovery

  /** After a wasm abort: a fresh worker, the same take. */
  private restartSimulation(): void {
    if (!this.bundle) return;
    const take = this.currentMotion();
    this.client.restart();
    this.frames.clear();
    void this.loadScene(take.scene, take, 'the current take', false, this.presetIndex);
  }

  // ------------------------------------------------------------------ wiring

  /** What each shortcut of the table does (Shortcuts.ts). */
  private readonly commands: Record<Command, (arg: number) => void> = {
    play: () => (this.modes.retime ? this.retimeNext(this.modes.retime) : this.togglePlay()),
    reset: () => this.reset(),
    retime: () => this.toggleRetime(),
    speed: (i) => this.setSpeed(SPEEDS[i]),
    undo: () => this.undo(),
    redo: () => this.redo(),
    delete: () => this.deleteSelected(),
    optimize: () => this.optimize(),
    gallery: () => this.showGallery(this.el.gallery.hidden !== false),
    escape: () => {
      if (this.modes.retime) this.cancelRetime();
      else if (this.modes.optimizing) this.optimizer.cancel();
      else if (!this.el.gallery.hidden) this.showGallery(false);
      else if (!this.el.sharePanel.hidden) this.page.showShare(false);
      else this.select(-1, false);
    },
  };

  private wire(): void {
    const el = this.el;
    const click = (b: HTMLElement, f: () => void) => b.addEventListener('click', f);
    click(el.play, () => this.togglePlay());
    click(el.reset, () => this.reset());
    click(el.retime, () => this.toggleRetime());
    click(el.undo, () => this.undo());
    click(el.redo, () => this.redo());
    click(el.clear, () => this.clearTake());
    click(el.del, () => this.deleteSelected());
    click(el.optimize, () => this.optimize());
    click(el.optCancel, () => this.optimizer.cancel());
    click(el.galleryBtn, () => this.showGallery(el.gallery.hidden !== false));
    click(el.errorDismiss, () => this.page.hideError());
    click(el.errorAction, () => {
      this.page.hideError();
      this.restartSimulation();
    });
    el.ghostToggle.addEventListener('change', () => {
      this.frames.invalidate();
      this.updateButtons();
    });
    el.speed.addEventListener('change', () => this.setSpeed(Number(el.speed.value)));
    el.scenes.addEventListener('change', () => {
      if (!this.index) return;
      el.motions.value = '';
      void this.loadScene(el.scenes.value, undefined, undefined, false, -1);
    });
    el.motions.addEventListener('change', () => {
      const v = el.motions.value;
      if (!this.index) return;
      if (v === '') void this.loadScene(this.bundle?.scene.id ?? this.index.scenes[0].id, undefined, undefined, false, -1);
      else this.choosePreset(Number(v));
    });
    window.addEventListener('keydown', (ev) => handleKey(ev, (c, arg) => this.commands[c](arg)));
    if (el.keys) renderLegend(el.keys);
    new MotionFiles({
      currentMotion: () => this.currentMotion(),
      open: (motion, source, note) => {
        this.restoredNote = note;
        return this.loadScene(motion.scene, motion, source, false, -1);
      },
      showError: (message) => this.showError(message, false),
    }, this.page, this.autosave);
  }

  // ------------------------------------------------------------------ errors and the test hook

  private showError(message: string, fatal: boolean): void {
    this.lastError = message;
    if (fatal) {
      this.fatal = true;
      this.playing = false;
    }
    this.page.showError(message, fatal);
    try {
      this.updateButtons();
    } catch {
      /* during construction */
    }
  }

  testInfo(): TestInfo {
    // eslint-disable-next-line @typescript-eslint/no-this-alias
    const app = this;
    const proj = (ghost: boolean, name: string) => {
      const v = app.view;
      const i = v ? v.segments.findIndex((s) => s.userData.segment === name) : -1;
      if (!v || i < 0) return null;
      const p = ghost ? v.projectGhost(i) : v.project(i);
      const r = v.canvas.getBoundingClientRect();
      return { x: r.left + p.x, y: r.top + p.y, visible: p.visible };
    };
    return Object.freeze({
      get ready() { return app.ready; },
      get time() { return app.frames.time; },
      get events() { return copyEvents(app.events); },
      get finishedHash() { return app.finalHash; },
      get takeHash() { return app.takeHash; },
      get takeCost() { return app.takeCost; },
      get verdictCode() { return app.verdict?.code ?? null; },
      get takeSteps() { return app.takeSteps; },
      get framesRendered() { return app.view?.framesRendered ?? 0; },
      get framesReceived() { return app.frames.received; },
      get segmentCount() { return app.view ? app.view.scene.children.filter((c) => c.userData.segment !== undefined).length : 0; },
      get playing() { return app.playing; },
      get speed() { return app.clock.speed; },
      get metrics() { return app.metrics ? { ...app.metrics } : null; },
      get lastError() { return app.lastError; },
      get undoDepth() { return app.edits.undoDepth; },
      get redoDepth() { return app.edits.redoDepth; },
      get retiming() { return app.modes.retime !== null; },
      get optimizing() { return app.modes.optimizing; },
      get mode() { return app.modes.mode; },
      get ghostSteps() { return app.ghostSteps; },
      get ghostVisible() { return app.view?.ghostVisible ?? false; },
      get selected() { return app.selected; },
      get poolSize() { return app.pool.size; },
      get busy() { return app.takeHash === null && app.modes.retime === null; },
      segmentNames: () => app.view?.segments.map((s) => String(s.userData.segment)) ?? [],
      project: (name: string) => proj(false, name),
      projectGhost: (name: string) => proj(true, name),
    });
  }
}

/** The index of the first event that differs between two lists (the shorter's length when one extends the other). */
function firstDiff(a: readonly MotionEvent[], b: readonly MotionEvent[]): number {
  const n = Math.min(a.length, b.length);
  for (let i = 0; i < n; i++) if (a[i].t !== b[i].t || a[i].action !== b[i].action || a[i].x !== b[i].x || a[i].y !== b[i].y) return i;
  return n;
}
