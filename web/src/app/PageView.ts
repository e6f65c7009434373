// The page's own elements (index.html) and how the app's state is written into them: the status
// line, the error banner, the judge's verdict, the entry cost, the selected event's detail, the
// retiming status and which buttons are enabled. Only writes the DOM; the state is the app's.
// (The 3D view, the palette, the timeline and the gallery are their own classes: render/, ui/.)
import type { MotionEvent } from '../model/motion';
import type { ActionDef } from '../model/palette';
import type { EntryMetrics } from '../sim/SimCore';
import type { HudItem, Sport, Verdict } from '../sports/sport';
import type { Goal } from '../model/goal';
import { SPEEDS } from './PlaybackClock';
import type { RetimeRun } from './RetimeRun';

function $<T extends HTMLElement>(id: string): T {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html has no #${id}`);
  return el as T;
}

export function option(value: string, label: string): HTMLOptionElement {
  const o = document.createElement('option');
  o.value = value;
  o.textContent = label;
  return o;
}

function span(className: string, text: string): HTMLSpanElement {
  const s = document.createElement('span');
  s.className = className;
  s.textContent = text;
  return s;
}

/** What the buttons' states are computed from. */
export interface ButtonState {
  /** The simulation is ready and has not failed. */
  can: boolean;
  ready: boolean;
  playing: boolean;
  finished: boolean;
  retiming: boolean;
  optimizing: boolean;
  selected: number;
  eventCount: number;
  undoDepth: number;
  redoDepth: number;
  undoLabel?: string;
  redoLabel?: string;
  /** The ghost of the take before an optimization is on screen. */
  ghostShown: boolean;
}

export class PageView {
  readonly el = {
    viewport: $('viewport'), viewMessage: $('view-message'), palette: $('palette'), timeline: $('timeline'),
    eventDetail: $('event-detail'), play: $<HTMLButtonElement>('btn-play'), reset: $<HTMLButtonElement>('btn-reset'),
    retime: $<HTMLButtonElement>('btn-retime'), retimeStatus: $('retime-status'),
    undo: $<HTMLButtonElement>('btn-undo'), redo: $<HTMLButtonElement>('btn-redo'), clear: $<HTMLButtonElement>('btn-clear'),
    del: $<HTMLButtonElement>('btn-delete'), speed: $<HTMLSelectElement>('speed'), motions: $<HTMLSelectElement>('motion-select'), scenes: $<HTMLSelectElement>('scene-select'),
    galleryBtn: $<HTMLButtonElement>('btn-gallery'), gallery: $('gallery'),
    exportTake: $<HTMLButtonElement>('btn-export'), importTake: $<HTMLInputElement>('import-file'), open: $<HTMLButtonElement>('btn-open'),
    exports: $<HTMLButtonElement>('btn-exports'), exportPanel: $('export-panel'), exportStatus: $('export-status'),
    exportSpeed: $<HTMLSelectElement>('export-speed'), exportCaption: $<HTMLInputElement>('export-caption'),
    share: $<HTMLButtonElement>('btn-share'), sharePanel: $('share-panel'), shareChallenge: $<HTMLInputElement>('share-challenge'),
    challenge: $('challenge'), shareLink: $<HTMLInputElement>('share-link'),
    shareCopy: $<HTMLButtonElement>('btn-share-copy'), shareStatus: $('share-status'),
    optSamples: $<HTMLInputElement>('opt-samples'), optRange: $<HTMLInputElement>('opt-range'),
    optimize: $<HTMLButtonElement>('btn-optimize'), optimizeAll: $<HTMLButtonElement>('btn-optimize-all'), optimizeSection: $('optimize-section'), optProgressRow: $('opt-progress-row'),
    optProgress: $<HTMLProgressElement>('opt-progress'), optProgressText: $('opt-progress-text'),
    optCancel: $<HTMLButtonElement>('btn-opt-cancel'), optResult: $('opt-result'),
    ghostToggle: $<HTMLInputElement>('ghost-toggle'), ghostLegend: $('ghost-legend'),
    verdict: $('judge-verdict'), dropOverlay: $('drop-overlay'),
    simTime: $('sim-time'), entryCost: $('entry-cost'), entryDetail: $('entry-detail'), stateHash: $('state-hash'),
    message: $('status-message'), sceneName: $('scene-name'), takeName: $('take-name'),
    errorBanner: $('error-banner'), errorText: $('error-text'), errorAction: $<HTMLButtonElement>('error-action'),
    errorDismiss: $<HTMLButtonElement>('error-dismiss'),
    keys: document.querySelector<HTMLElement>('.panel-section.keys'),
    rideHud: $('ride-hud'),
    help: $<HTMLButtonElement>('btn-help'), helpPanel: $('help-panel'), helpClose: $<HTMLButtonElement>('help-close'), helpKeys: $('help-keys'),
    cameraBar: $('camera-bar'), overlayBar: $('overlay-bar'), overlayReadout: $('overlay-readout'),
    plotPanel: $('plot-panel'), plot: $('plot'), plotSeries: $<HTMLSelectElement>('plot-series'), cameraFollow: $<HTMLButtonElement>('cam-follow'), cameraReset: $<HTMLButtonElement>('cam-reset'),
  };
  /** The HUD's value nodes, by line: written in place every frame, rebuilt only when the lines change. */
  private hudValues: Text[] = [];
  private hudLabels: string[] = [];
  private shownTime = '';

  constructor() {
    this.el.speed.replaceChildren(...SPEEDS.map((s) => option(String(s), s === 1 ? '1× real time' : `${s}×`)));
    this.el.speed.value = '1';
  }

  get ghostOn(): boolean {
    return this.el.ghostToggle.checked;
  }

  say(text: string): void {
    this.el.message.textContent = text;
    this.el.message.title = text;
  }

  viewMessage(text: string | null): void {
    this.el.viewMessage.hidden = text === null;
    this.el.viewMessage.textContent = text ?? '';
  }

  showError(message: string, fatal: boolean): void {
    this.el.errorText.textContent = message;
    this.el.errorAction.hidden = !fatal;
    this.el.errorBanner.hidden = false;
  }

  hideError(): void {
    this.el.errorBanner.hidden = true;
  }

  /** The playhead's time in the status bar (the text is only rewritten when it changes). */
  showTime(t: number): void {
    const text = `${t.toFixed(3)} s`;
    if (text === this.shownTime) return;
    this.shownTime = text;
    this.el.simTime.textContent = text;
  }

  showSpeed(s: number): void {
    this.el.speed.value = String(s);
  }

  showTakeName(name: string): void {
    this.el.takeName.textContent = name;
  }

  showShare(show: boolean): void {
    // Closing a panel gives the focus back to its opener.
    if (!show && this.el.sharePanel.contains(document.activeElement)) this.el.share.focus();
    this.el.sharePanel.hidden = !show;
    this.el.share.setAttribute('aria-expanded', String(show));
  }

  showGallery(show: boolean): void {
    if (!show && this.el.gallery.contains(document.activeElement)) this.el.galleryBtn.focus();
    this.el.gallery.hidden = !show;
    this.el.galleryBtn.setAttribute('aria-expanded', String(show));
    this.el.galleryBtn.classList.toggle('active', show);
  }

  /** Save, Export and Share need events. */
  showEventCount(n: number): void {
    this.el.exportTake.disabled = n === 0;
    this.el.exports.disabled = n === 0;
    this.el.share.disabled = n === 0;
  }

  /** A challenge's goal, and once the run has been seen, whether the take meets it (the page's own judging). */
  showChallenge(goal: Goal | null, sport: Sport | undefined, verdict: Verdict | null, runSeen: boolean): void {
    const el = this.el.challenge;
    el.hidden = !goal || !sport?.goal;
    if (!goal || !sport?.goal) return;
    const says = sport.goal.describe(goal);
    const check = runSeen ? sport.goal.check(goal, verdict as never) : null;
    el.classList.toggle('met', check?.met === true);
    el.textContent = `Challenge: ${says}. ${check ? (check.met ? `Met: ${check.why}.` : `Not yet: ${check.why}.`) : 'Play your take to its end to check it.'}`;
    el.dataset.met = String(check?.met ?? false);
  }

  showExports(show: boolean): void {
    if (!show && this.el.exportPanel.contains(document.activeElement)) this.el.exports.focus();
    this.el.exportPanel.hidden = !show;
    this.el.exports.setAttribute('aria-expanded', String(show));
  }

  /** The final hash and the judge's verdict (pending while the take is not simulated to its end,
   *  held back until the playhead has reached the end of the run: `runSeen`). */
  showTakeState(takeHash: string | null, verdict: Verdict | null, sport: Sport | undefined, retiming: boolean, eventCount: number, runSeen: boolean): void {
    const el = this.el;
    // An empty take has no result to name: no hash.
    el.stateHash.textContent = eventCount > 0 ? takeHash ?? '' : '';
    const box = el.verdict;
    if (!sport) {
      box.hidden = true;
      return;
    }
    box.hidden = false;
    box.replaceChildren();
    box.title = '';
    // No verdict to show yet (or none at all): a note in its place, in order of what is missing.
    const note = !takeHash ? ['pending', retiming ? 'retiming…' : 'live take — the judge scores it when the run ends']
      : !eventCount ? ['none', 'empty take: press the palette\'s buttons']
      : !runSeen ? ['pending', 'the judge\'s verdict shows when the run ends (play it, or End)']
      : !verdict ? ['none', sport.noVerdict]
      : null;
    if (note || !verdict) {
      box.dataset.code = '';
      box.className = `verdict ${note?.[0] ?? 'none'}`;
      box.appendChild(span('verdict-note', note?.[1] ?? sport.noVerdict));
      return;
    }
    const view = sport.view(verdict);
    box.dataset.code = verdict.code;
    box.className = 'verdict' + (view.good ? ' good' : '');
    // No separators between the parts: where the box wraps, a line never starts with a stray one.
    box.append(span('verdict-code', verdict.code), span('verdict-name', verdict.name), span('verdict-detail', view.details.join(' · ')));
    box.title = verdict.summary;
  }

  /** The water medium's entry sensor; the stat is hidden on scenes without water. */
  /** The sport's live readout over the view (the gamepad mode's HUD); no lines hide it. */
  showHud(items: readonly HudItem[]): void {
    const el = this.el.rideHud;
    let same = items.length === this.hudLabels.length;
    for (let i = 0; same && i < items.length; i++) same = items[i].label === this.hudLabels[i];
    if (!same) {
      this.hudLabels = items.map((h) => h.label);
      this.hudValues = [];
      el.replaceChildren(...items.flatMap((h) => {
        const dt = document.createElement('dt');
        dt.textContent = h.label;
        const dd = document.createElement('dd');
        const value = document.createTextNode(h.value);
        dd.append(value);
        this.hudValues.push(value);
        return [dt, dd];
      }));
      el.hidden = items.length === 0;
      return;
    }
    for (let i = 0; i < items.length; i++) if (this.hudValues[i].data !== items[i].value) this.hudValues[i].data = items[i].value;
  }

  showMetrics(m: EntryMetrics | null, water: boolean): void {
    const el = this.el;
    (el.entryCost.parentElement as HTMLElement).hidden = !water;
    if (!m || m.firstTouch === undefined) {
      el.entryCost.textContent = water ? '—' : 'n/a';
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

  /** The selected event's action and parameters, or what to do next. */
  showEventDetail(e: MotionEvent | undefined, action: ActionDef | undefined, armed: boolean, retiming: boolean, eventCount: number): void {
    const d = this.el.eventDetail;
    d.replaceChildren();
    if (!e || retiming) {
      d.textContent = retiming
        ? 'Press Space when each event should happen; the grey markers are still waiting.'
        : eventCount
          ? `${eventCount} event${eventCount === 1 ? '' : 's'}. Click a marker to select it; drag it to retime it; drag elsewhere to scrub.`
          : 'No events yet. Each palette press leaves a marker here.';
      d.classList.add('muted');
      return;
    }
    d.classList.remove('muted');
    const strong = document.createElement('strong');
    strong.textContent = action?.label ?? e.action;
    const hint = span('hint', armed
      ? 'Press inside its button (red cross-hairs) to change x, y · drag the marker to retime · Del deletes · Ctrl+C copies · Esc deselects'
      : 'Click its marker to edit it (or Shift+press in its button)');
    // The event's three numbers as fields: a change is one edit (EditCommands.setFields).
    const focused = document.activeElement instanceof HTMLInputElement ? document.activeElement.dataset.field : undefined;
    const fields = document.createElement('span');
    fields.className = 'event-fields';
    const field = (name: 't' | 'x' | 'y', value: number, label: string, step: string, max: string) => {
      const l = document.createElement('label');
      l.className = 'event-field';
      l.title = label;
      const input = document.createElement('input');
      Object.assign(input, { type: 'number', className: 'num', step, min: '0', max, value: String(value) });
      input.dataset.field = name;
      input.setAttribute('aria-label', `${name}: ${label}`);
      input.addEventListener('change', () => this.onEventField?.({ [name]: Number(input.value) }));
      l.append(name, input);
      fields.append(l);
      if (focused === name) queueMicrotask(() => input.focus());
    };
    field('t', e.t, 'time, s', 'any', '600');
    field('x', e.x, action?.x.label ?? 'x', '0.01', '1');
    field('y', e.y, action?.y.label ?? 'y', '0.01', '1');
    d.append(strong, ` at ${e.t.toFixed(3)} s · x ${e.x.toFixed(2)} (${action?.x.label ?? 'x'}) · y ${e.y.toFixed(2)} (${action?.y.label ?? 'y'})`, fields, hint);
  }

  /** The selected event's fields were changed (App wires it to EditCommands.setFields). */
  onEventField?: (fields: { t?: number; x?: number; y?: number }) => void;

  /** The retiming status beside the timeline; `label` names an event's action. */
  showRetimeStatus(run: RetimeRun | null, label: (e: MotionEvent) => string): void {
    const s = this.el.retimeStatus;
    s.hidden = !run;
    this.el.retime.classList.toggle('active', !!run);
    this.el.retime.setAttribute('aria-pressed', String(!!run));
    this.el.retime.querySelector('.btn-text')!.textContent = run ? 'Stop retiming' : 'Retime';
    document.body.classList.toggle('retiming', !!run);
    if (!run) return;
    const next = run.nextEvent;
    s.textContent = next
      ? `Retiming · Space = ${label(next)} (${run.placed + 1}/${run.queue.length}) · Esc cancels`
      : 'Retiming · all events placed';
  }

  showButtons(s: ButtonState): void {
    const el = this.el;
    const can = s.can;
    el.play.disabled = !can;
    el.reset.disabled = !can;
    el.clear.disabled = !can || s.eventCount === 0 || s.retiming;
    el.retime.disabled = !can || s.optimizing;
    el.undo.disabled = !can || (s.undoDepth === 0 && !s.retiming);
    el.redo.disabled = !can || s.redoDepth === 0 || s.retiming;
    el.del.disabled = !can || s.selected < 0 || s.retiming;
    el.optimize.disabled = !can || s.selected < 0 || s.optimizing || s.retiming;
    el.optimizeAll.disabled = !can || s.eventCount === 0 || s.optimizing || s.retiming;
    el.undo.title = s.undoLabel ? `Undo: ${s.undoLabel} (Ctrl+Z)` : 'Undo (Ctrl+Z)';
    el.redo.title = s.redoLabel ? `Redo: ${s.redoLabel} (Ctrl+Shift+Z)` : 'Redo (Ctrl+Shift+Z or Ctrl+Y)';
    el.play.classList.toggle('playing', s.playing);
    el.play.setAttribute('aria-pressed', String(s.playing));
    el.play.querySelector('.btn-text')!.textContent = s.playing ? 'Pause' : s.finished ? 'Replay' : 'Play';
    el.play.querySelector('.btn-icon')!.textContent = s.playing ? '❚❚' : s.finished ? '↻' : '▶';
    el.ghostLegend.hidden = !s.ghostShown;
    document.body.dataset.state = !s.ready ? 'loading' : s.finished ? 'finished' : s.playing ? 'playing' : 'paused';
  }
}
