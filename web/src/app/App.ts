// The page: wires the simulation worker, the 3D view, the action palette and the timeline, paces
// the simulation against the wall clock, and shows time, entry cost and the final state hash.
//
// Pacing: each animation frame adds (wall dt x speed) to an accumulator and, when no step request is
// in flight, asks the worker for floor(accumulator / dt) steps. The wall dt and the accumulator are
// clamped, so a slow frame (or a slow machine) slows the simulation down instead of spiralling.
// The worker answers every step with the latest poses; the view interpolates between the last two.
import { loadIndex, loadSceneBundle, type ModelIndex, type SceneBundle } from '../model/bundle';
import { parseMotion, serializeMotion, type Motion, type MotionEvent } from '../model/motion';
import { fetchReader } from '../model/readers';
import type { EntryMetrics } from '../sim/SimCore';
import { SceneView, WebGLUnavailableError } from '../render/SceneView';
import { Palette } from '../ui/Palette';
import { Timeline } from '../ui/Timeline';
import type { FromWorker } from '../worker/protocol';
import { SimClient } from './SimClient';

export const SPEEDS = [1, 0.5, 0.25, 0.1] as const;
const MAX_WALL_DT = 0.1; // s of wall time one animation frame may account for
const MAX_BACKLOG_WALL = 0.15; // s of wall time the accumulator may hold

export interface AppElements {
  viewport: HTMLElement;
  viewMessage: HTMLElement;
  palette: HTMLElement;
  timeline: HTMLElement;
  eventDetail: HTMLElement;
  play: HTMLButtonElement;
  reset: HTMLButtonElement;
  clear: HTMLButtonElement;
  speed: HTMLSelectElement;
  motions: HTMLSelectElement;
  exportTake: HTMLButtonElement;
  importTake: HTMLInputElement;
  simTime: HTMLElement;
  entryCost: HTMLElement;
  entryDetail: HTMLElement;
  stateHash: HTMLElement;
  message: HTMLElement;
  sceneName: HTMLElement;
  takeName: HTMLElement;
  errorBanner: HTMLElement;
  errorText: HTMLElement;
  errorAction: HTMLButtonElement;
  errorDismiss: HTMLButtonElement;
}

export interface TestInfo {
  readonly ready: boolean;
  readonly time: number;
  readonly events: MotionEvent[];
  readonly finishedHash: string | null;
  readonly framesRendered: number;
  readonly framesReceived: number;
  readonly segmentCount: number;
  readonly playing: boolean;
  readonly speed: number;
  readonly metrics: EntryMetrics | null;
  readonly lastError: string | null;
  segmentNames(): string[];
  /** A body's on-screen centre in page CSS pixels (null without a 3D view). */
  project(bodyName: string): { x: number; y: number; visible: boolean } | null;
}

export class App {
  private client: SimClient;
  private view: SceneView | null = null;
  private palette: Palette;
  private timeline: Timeline;
  private index?: ModelIndex;
  private bundle?: SceneBundle;
  private modelsBase: string;

  private ready = false;
  private dt = 0.001;
  private durationSteps = 0;
  private events: MotionEvent[] = [];
  private selected = -1;
  private playing = false;
  private autoplay = false;
  private speed = 1;
  private finished = false;
  private finalHash: string | null = null;
  private metrics: EntryMetrics | null = null;
  private takeName = 'untitled take';
  private motionDuration: number | undefined;
  /** Name and duration of the take being loaded, adopted when the worker is ready. */
  private pendingTake: { name: string; duration?: number } | null = null;
  private motionChoice = '';
  private lastError: string | null = null;
  private fatal = false;
  /** The worker holds a loaded simulation (a failed load leaves the previous one in place). */
  private workerHasSim = false;

  // Frames: the last two received, for interpolation; arrival times in ms.
  private prev: Float32Array | null = null;
  private curr: Float32Array | null = null;
  private prevT = 0;
  private currT = 0;
  private prevArrival = 0;
  private currArrival = 0;
  private framesReceived = 0;
  private acc = 0;
  private lastTick = -1;
  private shownTime = '';
  /** A frame arrived, or the last pose drawn was still between two frames. */
  private posesStale = true;

  constructor(private readonly el: AppElements) {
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
    this.palette = new Palette(
      el.palette,
      (a, x, y) => this.press(a, x, y),
      () => this.say('The run is over. Reset (R) to go back to t = 0 and record more actions.'),
      (a, x, y) => this.adjust(a, x, y),
    );
    this.timeline = new Timeline(el.timeline, (i) => this.select(i));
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
    const m = this.el.motions;
    m.replaceChildren();
    m.appendChild(option('', 'New take (empty)'));
    this.index.motions.forEach((mo, i) => m.appendChild(option(String(i), mo.code ? `${mo.code} — ${mo.name}` : mo.name)));
    await this.loadScene(this.index.scenes[0].id);
  }

  private async loadScene(sceneId: string, motion?: Motion, source?: string, autoplay = false): Promise<void> {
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
      }
    } catch (err) {
      this.showError(errText(err), false);
      return;
    }
    this.pendingTake = { name: motion?.name ?? 'untitled take', duration: motion?.duration };
    this.autoplay = autoplay;
    this.resetRunState();
    this.view?.recenter();
    this.say('Starting the simulation…');
    this.client.load(sceneId, this.modelsBase, motion, source);
  }

  private async loadMotionFile(file: string, autoplay: boolean): Promise<void> {
    try {
      const text = await fetchReader(this.modelsBase)(file);
      const motion = parseMotion(file, text);
      await this.loadScene(motion.scene, motion, file, autoplay);
    } catch (err) {
      this.showError(errText(err), false);
    }
  }

  private resetRunState(): void {
    this.finished = false;
    this.finalHash = null;
    this.metrics = null;
    this.acc = 0;
    this.el.stateHash.textContent = '';
    this.showMetrics();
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
        this.timeline.setDuration(msg.durationSteps * msg.dt);
        this.setEvents(msg.events, -1);
        if (this.pendingTake) {
          this.takeName = this.pendingTake.name;
          this.motionDuration = this.pendingTake.duration;
          this.el.takeName.textContent = this.takeName;
          this.pendingTake = null;
        }
        this.motionChoice = this.el.motions.value;
        this.hideError();
        this.playing = this.autoplay;
        this.autoplay = false;
        this.say(this.playing ? 'Playing.' : 'Ready. Press Play (Space) to run; press palette buttons to act at the current time.');
        this.updateButtons();
        break;
      case 'frame': {
        const now = performance.now();
        if (this.prev) this.client.recycle(this.prev);
        this.prev = this.curr;
        this.curr = msg.poses;
        this.framesReceived++;
        this.posesStale = true;
        if (msg.cause !== 'step' || !this.prev || this.prev.length !== this.curr.length) {
          // A jump (load/reset/restore): no interpolation across it.
          if (this.prev && this.prev.length === this.curr.length) this.prev.set(this.curr);
          else this.prev = null;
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
        if (msg.cause !== 'step') {
          this.finished = msg.finished;
          if (!msg.finished) {
            this.finalHash = null;
            this.el.stateHash.textContent = '';
          }
        }
        if (msg.finished && this.playing) this.playing = false;
        this.updateButtons();
        break;
      }
      case 'events': {
        const idx = msg.added ? findEvent(msg.events, msg.added) : msg.edited ?? -1;
        this.setEvents(msg.events, idx);
        if (msg.edited !== undefined) {
          const e = msg.events[msg.edited];
          const a = e && this.bundle?.palette.action(e.action);
          if (msg.rewound) {
            this.playing = false;
            this.resetRunState();
          }
          this.say(`Adjusted “${a?.label ?? e?.action}” to x ${e?.x.toFixed(2)}, y ${e?.y.toFixed(2)}` +
            (msg.rewound ? ' — back at t = 0: Play resimulates the take.' : '.'));
          this.updateButtons();
        }
        if (msg.added) {
          const a = this.bundle?.palette.action(msg.added.action);
          this.say(`Recorded “${a?.label ?? msg.added.action}” at ${msg.added.t.toFixed(3)} s (x ${msg.added.x.toFixed(2)}, y ${msg.added.y.toFixed(2)}).`);
        }
        break;
      }
      case 'finished':
        this.finished = true;
        this.playing = false;
        this.finalHash = msg.stateHash;
        this.metrics = msg.metrics;
        this.showMetrics();
        this.el.stateHash.textContent = msg.stateHash;
        this.say(msg.blownUp
          ? 'The run stopped early: the simulation became unstable.'
          : `Run finished at ${msg.time.toFixed(3)} s. Reset (R) to replay the take, or Clear to start a new one.`);
        this.updateButtons();
        break;
      case 'snapshot':
      case 'hash':
        break;
      case 'error':
        if (msg.kind === 'blownUp') this.playing = false;
        this.showError(msg.message, msg.fatal);
        if (msg.fatal) this.workerHasSim = false;
        if (msg.kind === 'model' && !this.ready) {
          // The worker kept its previous simulation, if it had one: carry on with it.
          this.ready = this.workerHasSim;
          this.pendingTake = null;
          this.autoplay = false;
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
      // Only re-pose (and so redraw) when something moved; an idle paused view costs nothing.
      if (this.curr && this.posesStale) {
        this.view.setPoses(this.prev ?? this.curr, this.curr, alpha);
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

  // ------------------------------------------------------------------ user actions

  private press(action: string, x: number, y: number): void {
    if (!this.ready || this.fatal) return;
    if (this.finished) {
      this.say('The run is over. Reset (R) to go back to t = 0 and record more actions.');
      return;
    }
    this.client.setAction(action, x, y);
  }

  /** Shift+press: moves the selected event's (x, y) when the press is in its action's button. */
  private adjust(action: string, x: number, y: number): void {
    if (!this.ready || this.fatal) return;
    const e = this.events[this.selected];
    if (!e || e.action !== action) {
      this.say('Shift+press adjusts the selected event: first click its marker on the timeline, then Shift+press in its button.');
      return;
    }
    this.client.editEvent(this.selected, x, y);
  }

  togglePlay(): void {
    if (!this.ready || this.fatal) return;
    if (this.finished) {
      // Play after the end replays the take from the start.
      this.reset();
      this.playing = true;
    } else this.playing = !this.playing;
    this.say(this.playing ? 'Playing.' : 'Paused.');
    this.updateButtons();
  }

  reset(): void {
    if (!this.ready) return;
    this.playing = false;
    this.resetRunState();
    this.client.reset();
    if (!this.fatal) this.hideError();
    this.say('Back at t = 0. The take is kept: Play replays it.');
    this.updateButtons();
  }

  clearTake(): void {
    if (!this.ready) return;
    this.playing = false;
    this.resetRunState();
    this.client.clearEvents();
    // Back to t = 0 too: a half-run whose events are gone could not be replayed.
    this.client.reset();
    this.setEvents([], -1);
    this.takeName = 'untitled take';
    this.motionDuration = undefined;
    this.el.takeName.textContent = this.takeName;
    this.el.motions.value = '';
    this.say('New take: press palette buttons while the simulation runs (or at t = 0).');
    this.updateButtons();
  }

  setSpeed(s: number): void {
    if (!SPEEDS.includes(s as (typeof SPEEDS)[number])) return;
    this.speed = s;
    this.el.speed.value = String(s);
    this.say(`Speed ${s === 1 ? 'real time' : `${s}× (slow motion)`}.`);
  }

  private select(i: number): void {
    this.selected = i >= 0 && i < this.events.length ? i : -1;
    this.timeline.setSelected(this.selected);
    this.palette.select(this.events[this.selected]);
    this.showEventDetail();
  }

  private setEvents(events: MotionEvent[], selected: number): void {
    this.events = events;
    this.selected = selected >= 0 && selected < events.length ? selected : -1;
    this.timeline.setEvents(events, this.selected);
    this.palette.select(this.events[this.selected]);
    this.showEventDetail();
    this.el.exportTake.disabled = events.length === 0;
  }

  private currentTake(): Motion {
    return { scene: this.bundle?.scene.id ?? '', name: this.takeName, events: this.events.map((e) => ({ ...e })), duration: this.motionDuration };
  }

  private exportTake(): void {
    const text = serializeMotion(this.currentTake());
    const url = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
    const a = document.createElement('a');
    a.href = url;
    a.download = `${this.takeName.replace(/[^a-z0-9]+/gi, '-').replace(/^-|-$/g, '').toLowerCase() || 'take'}.json`;
    a.click();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  }

  private async importTake(file: File): Promise<void> {
    try {
      const motion = parseMotion(file.name, await file.text());
      this.el.motions.value = '';
      await this.loadScene(motion.scene, motion, file.name, false);
    } catch (err) {
      this.showError(errText(err), false);
    }
  }

  /** After a wasm abort: a fresh worker, the same take, back at t = 0. */
  private restartSimulation(): void {
    if (!this.bundle) return;
    const take = this.currentTake();
    this.client.restart();
    this.prev = this.curr = null;
    void this.loadScene(take.scene, take, 'the current take', false);
  }

  private wire(): void {
    const el = this.el;
    el.play.addEventListener('click', () => this.togglePlay());
    el.reset.addEventListener('click', () => this.reset());
    el.clear.addEventListener('click', () => this.clearTake());
    el.speed.replaceChildren(...SPEEDS.map((s) => option(String(s), s === 1 ? '1× real time' : `${s}×`)));
    el.speed.value = '1';
    el.speed.addEventListener('change', () => this.setSpeed(Number(el.speed.value)));
    el.motions.addEventListener('change', () => {
      const v = el.motions.value;
      if (!this.index) return;
      if (v === '') {
        void this.loadScene(this.bundle?.scene.id ?? this.index.scenes[0].id, undefined, undefined, false);
        return;
      }
      const mo = this.index.motions[Number(v)];
      if (mo) void this.loadMotionFile(mo.file, true);
    });
    el.exportTake.addEventListener('click', () => this.exportTake());
    el.importTake.addEventListener('change', () => {
      const f = el.importTake.files?.[0];
      if (f) void this.importTake(f);
      el.importTake.value = '';
    });
    el.errorDismiss.addEventListener('click', () => this.hideError());
    el.errorAction.addEventListener('click', () => {
      this.hideError();
      this.restartSimulation();
    });
    window.addEventListener('keydown', (ev) => {
      if (ev.ctrlKey || ev.metaKey || ev.altKey) return;
      const t = ev.target as HTMLElement | null;
      if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA')) return;
      if (ev.code === 'Space' || ev.key === ' ') {
        ev.preventDefault();
        this.togglePlay();
      } else if (ev.key === 'r' || ev.key === 'R') {
        ev.preventDefault();
        this.reset();
      } else if (ev.key >= '1' && ev.key <= '4') {
        ev.preventDefault();
        this.setSpeed(SPEEDS[Number(ev.key) - 1]);
      }
    });
  }

  // ------------------------------------------------------------------ status and errors

  private updateButtons(): void {
    const el = this.el;
    const can = this.ready && !this.fatal;
    el.play.disabled = !can;
    el.reset.disabled = !can;
    el.clear.disabled = !can;
    el.play.classList.toggle('playing', this.playing);
    el.play.setAttribute('aria-pressed', String(this.playing));
    el.play.querySelector('.btn-text')!.textContent = this.playing ? 'Pause' : this.finished ? 'Replay' : 'Play';
    el.play.querySelector('.btn-icon')!.textContent = this.playing ? '❚❚' : this.finished ? '↻' : '▶';
    this.palette.setEnabled(can && !this.finished);
    document.body.dataset.state = !this.ready ? 'loading' : this.finished ? 'finished' : this.playing ? 'playing' : 'paused';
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
    if (!e) {
      d.textContent = this.events.length
        ? `${this.events.length} event${this.events.length === 1 ? '' : 's'}. Click a marker to see its parameters.`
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
    hint.textContent = 'Shift+press in its button to adjust';
    d.append(strong, ` at ${e.t.toFixed(3)} s · x ${e.x.toFixed(2)} (${a?.x.label ?? 'x'}) · y ${e.y.toFixed(2)} (${a?.y.label ?? 'y'})`, hint);
  }

  private say(text: string): void {
    this.el.message.textContent = text;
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
    this.updateButtonsSafe();
  }

  private updateButtonsSafe(): void {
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
    return Object.freeze({
      get ready() { return app.ready; },
      get time() { return app.currT; },
      get events() { return app.events.map((e) => ({ ...e })); },
      get finishedHash() { return app.finalHash; },
      get framesRendered() { return app.view?.framesRendered ?? 0; },
      get framesReceived() { return app.framesReceived; },
      get segmentCount() { return app.view ? app.view.scene.children.filter((c) => c.userData.segment !== undefined).length : 0; },
      get playing() { return app.playing; },
      get speed() { return app.speed; },
      get metrics() { return app.metrics ? { ...app.metrics } : null; },
      get lastError() { return app.lastError; },
      segmentNames: () => app.view?.segments.map((s) => String(s.userData.segment)) ?? [],
      project: (name: string) => {
        const v = app.view;
        if (!v) return null;
        const i = v.segments.findIndex((s) => s.userData.segment === name);
        if (i < 0) return null;
        const p = v.project(i);
        const r = v.canvas.getBoundingClientRect();
        return { x: r.left + p.x, y: r.top + p.y, visible: p.visible };
      },
    });
  }
}

function option(value: string, label: string): HTMLOptionElement {
  const o = document.createElement('option');
  o.value = value;
  o.textContent = label;
  return o;
}

function findEvent(events: MotionEvent[], e: MotionEvent): number {
  for (let i = events.length - 1; i >= 0; i--) {
    const f = events[i];
    if (f.t === e.t && f.action === e.action && f.x === e.x && f.y === e.y) return i;
  }
  return -1;
}

function errText(err: unknown): string {
  return err instanceof Error ? err.message : String(err);
}
