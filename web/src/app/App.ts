// The page: composes the simulation worker (SimClient), the 3D view, the palette, the timeline,
// the gallery and the app's parts, loads scenes and motions, runs the frame loop and wires the
// page's controls and keys to the commands:
//   AppState           what the app knows (the transport, the take, its result), shared by the parts;
//   Screen             renders that state on the page (PageView, timeline, palette, gallery);
//   WorkerRouter       the worker's messages into the state and the page;
//   Transport          play, reset, speed, seek and scrub;  EditCommands: press, move, delete,
//                      clear, undo, redo;  RetimeCommands: retime mode;  TimingOptimizer: optimize mode;
//   TakeEdits          the take's one event list, its revisions and undo;  Modes, RetimeRun;
//   PlaybackClock      wall time x speed -> steps;  FrameInterpolator: the view between two frames;
//   Persistence        files, share links, autosave (MotionFiles: their controls);  Shortcuts: keys.
// The worker holds the take (every edit resimulates it to the end from its nearest saved state, as
// fast as it can); the page moves a playhead through it.
import { loadIndex, loadSceneBundle, type ModelIndex } from '../model/bundle';
import { parseMotion, type Motion, type MotionEvent } from '../model/motion';
import { fetchReader } from '../model/readers';
import { sportById, sportOf } from '../sports';
import { CAMERA_VIEWS, WebGLUnavailableError, type CameraView } from '../render/cameraViews';
import type { SceneView } from '../render/SceneView';
import { TakeExports } from './Exports';
import { FindPanel } from './FindPanel';
import { VideoRecorder } from './VideoRecorder';
import { Gallery } from '../ui/Gallery';
import { Palette } from '../ui/Palette';
import { Timeline } from '../ui/Timeline';
import { AppState } from './AppState';
import { EditCommands } from './EditCommands';
import { FrameInterpolator } from './FrameInterpolator';
import { OptimizerPool } from './OptimizerPool';
import { PhysicsProbe } from './PhysicsProbe';
import { PlotPanel } from '../ui/PlotPanel';
import type { ProbeFlags } from '../render/ProbeOverlays';
import { option, PageView } from './PageView';
import { MotionFiles } from './MotionFiles';
import { Autosave, dropFragment, errText, startMotion } from './Persistence';
import { MAX_WALL_DT, SPEEDS } from './PlaybackClock';
import { RetimeCommands } from './RetimeCommands';
import { Screen } from './Screen';
import { handleKey, renderLegend, RIDE_SHORTCUTS, SHORTCUTS, type Command, type Shortcut } from './Shortcuts';
import { SimClient } from './SimClient';
import { testInfo, type TestInfo } from './TestInfo';
import { TimingOptimizer, type OptimizeHost } from './TimingOptimizer';
import { PaceMeter } from './PaceMeter';
import { RideMode } from './RideMode';
import { Transport } from './Transport';
import { WorkerRouter } from './WorkerRouter';
import { scenePresets } from '../sports/find';

export { SPEEDS } from './PlaybackClock';
export { AUTOSAVE_KEY } from './Persistence';
export type { TestInfo } from './TestInfo';

export class App {
  private readonly page = new PageView();
  private readonly el = this.page.el;
  private readonly state = new AppState();
  private readonly client: SimClient;
  private readonly pool = new OptimizerPool();
  private find?: FindPanel;
  private view: SceneView | null = null;
  private readonly palette: Palette;
  private readonly timeline: Timeline;
  private readonly gallery: Gallery;
  private readonly screen: Screen;
  private readonly transport: Transport;
  private readonly editing: EditCommands;
  private readonly retiming: RetimeCommands;
  private readonly router: WorkerRouter;
  private readonly optimizer: TimingOptimizer;
  private readonly frames: FrameInterpolator;
  private readonly plot: PlotPanel;
  private readonly probe: PhysicsProbe;
  private probeFlags: ProbeFlags = { contacts: false, balance: false, edge: false }; // (a value from render/ would pull three.js into this chunk)
  private plotOn = false;
  private readoutShown = NaN;
  private readonly autosave = new Autosave(() => localStorage, () => (this.state.ready && this.state.bundle ? this.state.currentMotion() : null));
  private index?: ModelIndex;
  /** The gamepad ride's devices and panel, while the scene's palette has channels. */
  private ride: RideMode | null = null;
  /** Whether playback keeps the asked pace; told once per slowdown (PaceMeter.ts). */
  private readonly pace = new PaceMeter();
  private paceTold = false;
  private readonly modelsBase = new URL('models/', document.baseURI).href;
  /** The frame loop's callback, made once (nothing is allocated per frame). */
  private readonly loop = (now: number) => this.tick(now);

  constructor() {
    const el = this.el;
    const s = this.state;
    this.client = new SimClient({
      onMessage: (m) => this.router.route(m),
      onWorkerError: (msg) => this.showError(`The simulation worker failed: ${msg}`, true),
    });
    this.frames = new FrameInterpolator(this.client);
    this.palette = new Palette(el.palette, (a, x, y, shift) => this.editing.press(a, x, y, shift), () => this.page.say('Wait for the simulation to be ready.'));
    this.timeline = new Timeline(el.timeline, { select: (i) => this.editing.select(i, true), move: (i, t) => this.editing.move(i, t), scrub: (t, done) => this.transport.scrub(t, done) });
    this.gallery = new Gallery(el.gallery, (i) => {
      this.showGallery(false);
      this.choosePreset(i);
    }, () => this.showGallery(false));
    const screen = this.screen = new Screen(s, this.page, this.timeline, this.palette, this.gallery, () => this.view);
    // The take time on screen: at a key's own instant (interpolated between the frames drawn), else the last frame's.
    const playhead = (atMs?: number) => {
      if (atMs === undefined) return this.frames.time;
      const speed = s.playing && !s.reverse ? s.clock.speed * s.clock.rate : 0;
      return this.frames.timeAt(atMs, speed, MAX_WALL_DT * speed);
    };
    this.transport = new Transport(s, screen, this.client, { cancelRetime: () => this.retiming.cancel() });
    this.editing = new EditCommands(s, screen, this.client, this.transport, this.autosave,
      { playhead, cancelRetime: () => this.retiming.cancel(), cancelModes: () => this.retiming.cancelModes() });
    this.retiming = new RetimeCommands(s, screen, this.client, this.transport, this.editing, { playhead, cancelOptimize: () => this.optimizer.cancel() });
    this.router = new WorkerRouter(s, screen, this.frames, this.transport, this.editing, this.retiming, this.autosave);
    this.optimizer = new TimingOptimizer(this.optimizeHost(), s.modes, this.pool, this.client, this.timeline, this.page);
    this.plot = new PlotPanel(el.plot, el.plotSeries, (t, done) => this.transport.scrub(t, done));
    this.timeline.followLayout((v0, v1, width) => this.plot.setView(v0, v1, width));
    this.probe = new PhysicsProbe(this.pool, {
      currentMotion: () => this.state.currentMotion(),
      modelsBase: this.modelsBase,
      show: (track) => {
        this.view?.setProbeTrack(track);
        this.plot.setTrack(track);
      },
      say: (message) => this.page.say(message),
    });
    screen.onMarks = (complete) => this.probe.takeChanged(complete);
    this.wire();
    requestAnimationFrame(this.loop);
  }

  // ------------------------------------------------------------------ start-up and loading

  async start(): Promise<void> {
    this.page.say('Loading models…');
    // three.js and the view are a chunk of their own: fetched and started while the models load.
    const viewReady = this.startView();
    try {
      this.index = await loadIndex(fetchReader(this.modelsBase));
    } catch (err) {
      this.showError(`Could not load the model index: ${errText(err)}`, false);
      return;
    }
    await viewReady;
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
    this.state.restoredNote = open.note ?? null;
    this.state.goal = open.goal ?? null;
    await this.loadScene(open.motion?.scene ?? this.index.scenes[0].id, open.motion, open.source, false, -1);
  }

  /** Loads the 3D view's chunk and starts it; without WebGL, says so and leaves the view out. */
  private async startView(): Promise<void> {
    try {
      const { SceneView } = await import('../render/SceneView');
      await nextTask(); // the chunk's evaluation and WebGL's start are separate tasks
      this.view = new SceneView(this.el.viewport, (lost) => {
        this.page.viewMessage(lost ? 'The 3D view lost its WebGL context. It will come back when the browser restores it; the simulation keeps running.' : null);
      });
    } catch (err) {
      const why = err instanceof WebGLUnavailableError ? err.message : errText(err);
      this.page.viewMessage(`3D view unavailable: WebGL could not start (${why}). The simulation, palette and timeline still work.`);
    }
  }

  private async loadScene(sceneId: string, motion?: Motion, source?: string, autoplay = false, preset = -1): Promise<void> {
    const s = this.state;
    this.retiming.cancelModes();
    s.ready = false;
    s.playing = false;
    this.screen.updateButtons();
    try {
      if (!s.bundle || s.bundle.scene.id !== sceneId) {
        const bundle = await loadSceneBundle(fetchReader(this.modelsBase), sceneId, this.index);
        s.bundle = bundle;
        this.palette.build(bundle.palette);
        this.timeline.setPalette(bundle.palette);
        this.plot.setDofs(bundle.character.dofs.map((d) => d.id));
        this.ride?.dispose();
        this.ride = RideMode.supports(bundle.palette)
          ? new RideMode(bundle.palette, this.el.viewport, this.el.palette.closest('.panel') ?? this.el.palette, {
            press: (action, x, y) => this.editing.press(action, x, y, false),
            stoppedDriving: () => this.client.requestControls(),
          })
          : null;
        if (!this.ride) this.screen.showHud([]);
        if (this.el.keys) renderLegend(this.el.keys, this.shortcuts);
        // A ride's run is its recorded sticks: no timing optimization (TimingOptimizer.run says why).
        this.el.optimizeSection.hidden = !!this.ride;
        this.find?.update();
        await nextTask(); // the palette is drawn before the scene's meshes are built
        this.view?.build(bundle);
        this.el.sceneName.textContent = bundle.scene.name;
        this.el.scenes.value = bundle.scene.id;
      }
    } catch (err) {
      this.showError(errText(err), false);
      this.el.scenes.value = s.bundle?.scene.id ?? '';
      s.ready = s.workerHasSim;
      this.screen.updateButtons();
      return;
    }
    s.pendingTake = { name: motion?.name ?? 'untitled take', duration: motion?.duration, preset };
    s.loop = null; // a loop belongs to the take it was set on
    this.screen.showLoop();
    // The take on screen is going: no hash or verdict of it may stand for the one loading.
    s.takeHash = null;
    s.verdict = null;
    this.screen.showTakeState();
    s.autoplay = autoplay;
    this.view?.recenter();
    this.page.say('Starting the simulation…');
    this.client.load(sceneId, this.modelsBase, motion, source, s.edits.bump());
  }

  private async loadMotionFile(file: string, autoplay: boolean, preset: number): Promise<void> {
    try {
      const motion = parseMotion(file, await fetchReader(this.modelsBase)(file));
      await this.loadScene(motion.scene, motion, file, autoplay, preset);
    } catch (err) {
      this.showError(errText(err), false);
      this.el.motions.value = this.state.motionChoice;
    }
  }

  private choosePreset(i: number): void {
    const mo = this.index?.motions[i];
    if (!mo) return;
    this.el.motions.value = String(i);
    void this.loadMotionFile(mo.file, true, i);
  }

  /** After a wasm abort: a fresh worker, the same take. */
  private restartSimulation(): void {
    if (!this.state.bundle) return;
    const take = this.state.currentMotion();
    this.client.restart();
    this.frames.clear();
    void this.loadScene(take.scene, take, 'the current take', false, this.state.presetIndex);
  }

  // ------------------------------------------------------------------ frame loop (no allocation)

  private tick(now: number): void {
    requestAnimationFrame(this.loop);
    const s = this.state;
    const live = s.playing && !s.reverse && s.ready && !s.finished && !s.fatal;
    this.ride?.frame(now, live);
    this.transport.wrapLoop();
    if (s.playing && s.reverse && s.ready) {
      // Backward play (J): the take is simulated; seek back through it at the asked pace.
      const back = s.clock.tick(now, true, !this.transport.seeking);
      if (back > 0) this.transport.reverseBy(back);
    } else {
      let steps = s.clock.tick(now, live, !this.client.inFlight);
      // Inside a loop a request stops at its end (then the playhead wraps).
      if (s.loop && s.playheadStep < s.loop.to) steps = Math.min(steps, s.loop.to - s.playheadStep);
      if (steps > 0) this.client.step(steps, this.ride?.controls);
    }
    this.pace.tick(now, this.frames.time, s.clock.speed, live);
    if (this.pace.behind !== this.paceTold) {
      this.paceTold = this.pace.behind;
      if (this.paceTold) this.page.say(`Playing at ${Math.round(this.pace.ratio * 100)} % of the ${s.clock.speed}× asked: this machine cannot keep that pace here. Slow motion (keys 2-4) plays smoothly.`);
    }
    const alpha = this.frames.alpha(now);
    if (this.view) {
      const showGhost = this.page.ghostOn && this.frames.hasGhost && s.ghostSteps > 0;
      this.view.setGhostVisible(showGhost);
      // Only re-posed (and so redrawn) when something moved; an idle paused view costs nothing.
      this.frames.pose(this.view, alpha, showGhost);
      this.view.showMarksAt(this.frames.shownTime(alpha));
      this.view.render();
    }
    this.timeline.setTime(this.frames.shownTime(alpha));
    if (this.plotOn) this.plot.setTime(this.frames.shownTime(alpha));
    if (this.probeFlags.edge) this.showEdgeReadout(this.frames.shownTime(alpha));
    this.page.showTime(this.frames.time);
  }

  /** The overlay bar's edge angle at the playhead; the text is only written when it changes. */
  private showEdgeReadout(t: number): void {
    // The take's probe track where there is one; while driving a take, the worker's live reading.
    const probed = this.probe.current !== null;
    const deg = probed ? this.view?.edgeAt(t) ?? NaN : this.state.liveEdgeDeg;
    // A number per state, so a frame that changes nothing builds no string.
    const key = !probed && Number.isNaN(deg) ? -1e9 : Number.isNaN(deg) ? -2e9 : Math.round(deg);
    if (key === this.readoutShown) return;
    this.readoutShown = key;
    this.el.overlayReadout.textContent = key === -1e9 ? 'edge …' : key === -2e9 ? 'no edge' : `edge ${key}°`;
  }

  // ------------------------------------------------------------------ optimize mode

  private optimize(): void {
    if (this.state.usable) void this.optimizer.run();
  }

  private optimizeHost(): OptimizeHost {
    const s = this.state;
    return {
      get dt() { return s.dt; },
      get durationSteps() { return s.durationSteps; },
      get sceneId() { return s.bundle!.scene.id; },
      modelsBase: this.modelsBase,
      get events() { return s.events; },
      get selected() { return s.selected; },
      get driven() { return (s.bundle?.palette.channels.length ?? 0) > 0; },
      revision: () => s.edits.revision,
      label: (e: MotionEvent) => s.label(e),
      say: (text: string) => this.page.say(text),
      showError: (message: string) => this.showError(message, false),
      began: () => {
        s.playing = false;
        this.screen.updateButtons();
      },
      ended: () => this.screen.updateButtons(),
      commit: (events: MotionEvent[], label: string, i: number) => {
        this.editing.edit(events, label, { ghost: true, keepCurve: true, select: i, armed: true });
        this.transport.seek(0);
        s.playing = true;
      },
    };
  }

  // ------------------------------------------------------------------ wiring

  private showGallery(show: boolean): void {
    this.page.showGallery(show);
    if (show) this.gallery.focusFirst();
  }

  /** Back 3 s from the playhead and play: after a fall, the rider takes over from before it (the
   *  first stick moved cuts the take there and rides on live). */
  private checkpoint(): void {
    const s = this.state;
    if (!s.usable || s.modes.mode !== 'normal') return;
    const step = Math.max(0, Math.round((this.frames.time - 3) / s.dt));
    s.finished = false;
    this.transport.seek(step);
    s.playing = true;
    this.page.say(`Checkpoint: from ${(step * s.dt).toFixed(1)} s. Take the controls to ride on from here.`);
    this.screen.updateButtons();
  }

  private showError(message: string, fatal: boolean): void {
    this.state.failed(message, fatal);
    this.screen.showError(message, fatal);
  }

  /** The key table in force: on a ride its sticks and buttons have the arrows and J, K, L. */
  private get shortcuts(): readonly Shortcut[] {
    return this.ride ? RIDE_SHORTCUTS : SHORTCUTS;
  }

  /** The help panel: the keys (the same table as the legend) and the tour; closing gives the focus back to its opener. */
  private showHelp(show: boolean): void {
    const el = this.el;
    if (show === (el.helpPanel.hidden === false)) return;
    if (show) {
      renderLegend(el.helpKeys, this.shortcuts);
      this.helpOpener = document.activeElement instanceof HTMLElement ? document.activeElement : el.help;
    }
    el.helpPanel.hidden = !show;
    el.help.setAttribute('aria-expanded', String(show));
    if (show) el.helpClose.focus();
    else (this.helpOpener ?? el.help).focus();
  }

  private helpOpener: HTMLElement | null = null;

  /** A camera preset (SceneView.setView), shown pressed in the camera bar. */
  private setCameraView(view: CameraView): void {
    if (!this.view) return;
    this.view.setView(view);
    for (const b of this.el.cameraBar.querySelectorAll<HTMLButtonElement>('[data-view]')) b.setAttribute('aria-pressed', String(b.dataset.view === view));
    this.page.say(`Camera: ${view}${this.view.following ? '' : ' (not following)'}.`);
  }

  private setCameraFollow(on: boolean): void {
    if (!this.view) return;
    this.view.setFollowing(on);
    this.el.cameraFollow.setAttribute('aria-pressed', String(on));
    this.page.say(on ? 'The camera follows the athlete.' : 'The camera stays where it is: orbit around that point.');
  }

  /** What each shortcut of the table does (Shortcuts.ts). */
  private readonly commands: Record<Command, (arg: number, atMs?: number) => void> = {
    play: (_arg, atMs) => (this.state.modes.retime ? this.retiming.next(atMs) : this.transport.togglePlay()),
    reset: () => this.transport.reset(),
    end: () => this.transport.toEnd(),
    frame: (i) => this.transport.stepFrames([-1, 1, -10, 10][i]),
    shuttle: (i) => this.transport.shuttle(i),
    loop: (i) => this.transport.setLoop((['from', 'to', 'clear'] as const)[i]),
    view: () => this.setCameraView(CAMERA_VIEWS[(CAMERA_VIEWS.indexOf(this.view?.view ?? 'default') + 1) % CAMERA_VIEWS.length]),
    follow: () => this.setCameraFollow(!(this.view?.following ?? true)),
    help: () => this.showHelp(this.el.helpPanel.hidden !== false),
    copy: () => this.editing.copy(),
    paste: () => this.editing.paste(),
    retime: () => this.retiming.toggle(),
    speed: (i) => this.transport.setSpeed(SPEEDS[i]),
    undo: () => this.editing.undo(),
    redo: () => this.editing.redo(),
    delete: () => this.editing.deleteSelected(),
    optimize: () => this.optimize(),
    gallery: () => this.showGallery(this.el.gallery.hidden !== false),
    checkpoint: () => this.checkpoint(),
    escape: () => {
      if (this.state.modes.retime) this.retiming.cancel();
      else if (this.state.modes.optimizing) this.optimizer.cancel();
      else if (!this.el.gallery.hidden) this.showGallery(false);
      else if (!this.el.helpPanel.hidden) this.showHelp(false);
      else if (!this.el.sharePanel.hidden) this.page.showShare(false);
      else this.editing.select(-1, false);
    },
  };

  private wire(): void {
    const el = this.el;
    const click = (b: HTMLElement, f: () => void) => b.addEventListener('click', f);
    click(el.play, () => this.transport.togglePlay());
    click(el.reset, () => this.transport.reset());
    click(el.retime, () => this.retiming.toggle());
    click(el.undo, () => this.editing.undo());
    click(el.redo, () => this.editing.redo());
    click(el.clear, () => this.editing.clear());
    click(el.del, () => this.editing.deleteSelected());
    click(el.optimize, () => this.optimize());
    click(el.optimizeAll, () => { if (this.state.usable) void this.optimizer.runAll(); });
    click(el.optCancel, () => this.optimizer.cancel());
    click(el.galleryBtn, () => this.showGallery(el.gallery.hidden !== false));
    click(el.errorDismiss, () => this.page.hideError());
    click(el.errorAction, () => {
      this.page.hideError();
      this.restartSimulation();
    });
    el.ghostToggle.addEventListener('change', () => {
      this.frames.invalidate();
      this.screen.updateButtons();
    });
    el.speed.addEventListener('change', () => this.transport.setSpeed(Number(el.speed.value)));
    el.scenes.addEventListener('change', () => {
      if (!this.index) return;
      el.motions.value = '';
      void this.loadScene(el.scenes.value, undefined, undefined, false, -1);
    });
    el.motions.addEventListener('change', () => {
      const v = el.motions.value;
      if (!this.index) return;
      if (v === '') void this.loadScene(this.state.bundle?.scene.id ?? this.index.scenes[0].id, undefined, undefined, false, -1);
      else this.choosePreset(Number(v));
    });
    for (const b of el.cameraBar.querySelectorAll<HTMLButtonElement>('[data-view]')) b.addEventListener('click', () => this.setCameraView(b.dataset.view as CameraView));
    el.cameraFollow.addEventListener('click', () => this.setCameraFollow(!(this.view?.following ?? true)));
    el.cameraReset.addEventListener('click', () => this.view?.recenter());
    // The physics overlays: each button a toggle.
    const overlayButtons = [...el.overlayBar.querySelectorAll<HTMLButtonElement>('[data-overlay]')];
    for (const b of overlayButtons) b.addEventListener('click', () => {
      b.setAttribute('aria-pressed', String(b.getAttribute('aria-pressed') !== 'true'));
      const on = (k: string) => overlayButtons.some((o) => o.dataset.overlay === k && o.getAttribute('aria-pressed') === 'true');
      this.view?.setOverlayFlags({ com: on('com'), parabola: on('parabola'), momentum: on('momentum'), onion: on('onion') });
      this.probeFlags = { contacts: on('contacts'), balance: on('balance'), edge: on('edge') };
      this.view?.setProbeFlags(this.probeFlags);
      this.plotOn = on('plot');
      el.plotPanel.hidden = !this.plotOn;
      if (this.plotOn) this.timeline.relayout();
      el.overlayReadout.hidden = !this.probeFlags.edge;
      this.readoutShown = NaN;
      const f = this.probeFlags;
      this.probe.setWanted(f.contacts || f.balance || f.edge || this.plotOn);
    });
    el.help.addEventListener('click', () => this.showHelp(el.helpPanel.hidden !== false));
    this.page.onEventField = (fields) => this.editing.setFields(this.state.selected, fields);
    el.helpClose.addEventListener('click', () => this.showHelp(false));
    // Which focus the pointer gave (a click on a button): Space is then still the page's.
    const pointerFocus = new WeakSet<EventTarget>();
    let pointerAt = -Infinity;
    document.addEventListener('pointerdown', () => (pointerAt = performance.now()), true);
    document.addEventListener('keydown', () => (pointerAt = -Infinity), true); // Tab after a click: the keyboard's
    document.addEventListener('focusin', (ev) => {
      if (!ev.target) return;
      if (performance.now() - pointerAt < 1000) pointerFocus.add(ev.target);
      else pointerFocus.delete(ev.target);
    }, true);
    window.addEventListener('keydown', (ev) => handleKey(ev, (c, arg) => this.commands[c](arg, ev.timeStamp), this.shortcuts, (t) => !pointerFocus.has(t as EventTarget)));
    if (el.keys) renderLegend(el.keys);
    new MotionFiles({
      currentMotion: () => this.state.currentMotion(),
      open: (motion, source, note, goal) => {
        this.state.restoredNote = note;
        this.state.goal = goal ?? null;
        return this.loadScene(motion.scene, motion, source, false, -1);
      },
      goalOfTake: () => {
        const s = this.state, sport = s.bundle ? sportOf(s.bundle) : undefined;
        return s.verdict && sport?.goal ? sport.goal.fromVerdict(s.verdict as never) : null;
      },
      showError: (message) => this.showError(message, false),
    }, this.page, this.autosave);
    this.find = new FindPanel(this.page, this.pool, {
      bundle: () => this.state.bundle ?? null,
      currentMotion: () => this.state.currentMotion(),
      modelsBase: this.modelsBase,
      presets: (sceneId) => (this.index ? scenePresets(fetchReader(this.modelsBase), this.index, sceneId) : Promise.resolve([])),
      open: (motion, note) => {
        this.state.restoredNote = note;
        return this.loadScene(motion.scene, motion, 'the search', true, -1);
      },
    });
    new TakeExports(this.page, this.pool, {
      currentMotion: () => this.state.currentMotion(),
      bundle: () => this.state.bundle ?? null,
      modelsBase: this.modelsBase,
      recordVideo: (speed, caption) => this.recordVideo(speed, caption),
    });
  }

  /**
   * The video export: plays the take from the start at `speed` with the view's camera as it is,
   * recording each drawn frame (with the verdict as a caption), and gives the WebM once it ends.
   */
  private async recordVideo(speed: number, caption: boolean): Promise<Blob> {
    const view = this.view, s = this.state;
    if (!view) throw new Error('there is no 3D view to record (WebGL did not start)');
    if (!s.ready || s.modes.retime || s.modes.optimizing) throw new Error('wait for the take (or finish retiming or optimizing)');
    const v = s.verdict;
    const recorder = new VideoRecorder(view.canvas, caption ? (v ? `${v.code}  ${v.name} · ${v.summary}` : s.currentMotion().name) : null);
    const speedBefore = s.clock.speed;
    this.transport.reset();
    this.transport.setSpeed(speed);
    view.afterRender = () => recorder.frame();
    recorder.start();
    this.transport.togglePlay();
    try {
      // Until the take has played to its end (or playing was stopped).
      await new Promise<void>((resolve) => {
        const check = () => (s.playing ? setTimeout(check, 100) : resolve());
        setTimeout(check, 100);
      });
    } finally {
      view.afterRender = null;
      this.transport.setSpeed(speedBefore);
    }
    return recorder.stop();
  }

  testInfo(): TestInfo {
    return testInfo({ state: this.state, frames: this.frames, pool: this.pool, view: () => this.view });
  }
}

/** Lets the browser paint and handle input before going on (one long start-up task made several). */
function nextTask(): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, 0));
}
