// The timeline under the palette: a 0..duration axis with ticks, one marker per recorded event
// (coloured per action, with a short label), a playhead at the current time, and the cost curve of
// the last timing optimization (the paper's Figure 2: blue line segments over the sampled times).
// A driven take (a gamepad ride) also shows its recorded sticks: one line per control channel,
// -1 at the bottom of the lane to +1 at the top, under the markers, so events and controls share
// one timeline.
//
// Pointer:
//   - click a marker: selects its event (the palette then shows its cross-hairs);
//   - drag a marker: moves its event in time, snapped to the simulation step. A marker cannot pass
//     its neighbours (it stops at their time), so the order of the events never changes;
//   - press or drag anywhere else: scrubs the playhead through the simulated take.
// Keyboard on a focused marker: Enter selects, ←/→ nudge by one step (Shift: 10 steps).
// Zoom: the wheel over the timeline zooms the time axis about the pointer, Shift+wheel (or a
// sideways wheel) pans, a double-click fits the whole take again.
//
// Each marker carries data-action, data-t, data-x, data-y (and data-index) for tools and tests;
// each curve point data-t and data-cost (empty for an invalid sample) and the best one data-best.
import { clampEventTime, type MotionEvent } from '../model/motion';
import { CONTROL_SCALE, ControlTrack } from '../model/controlTrack';
import type { ChannelDef, PaletteDef } from '../model/palette';
import { actionColor, shortLabel, svg, svgText } from './svg';

const HEIGHT = 104;
/** The time axis's margins (px): the plot panel under the timeline lines its times up with these. */
export const PAD_L = 14;
export const PAD_R = 14;

/** The x (in the svg's own units, `width` wide) of time t on an axis showing [view0, view1]. */
export function timeToX(t: number, view0: number, view1: number, width: number): number {
  const f = Math.min(1, Math.max(0, (t - view0) / (view1 - view0 || 1)));
  return PAD_L + f * (width - PAD_L - PAD_R);
}

/** The time under a pointer at clientX over `svg`, on that axis (clamped to the window). */
export function clientXToTime(svg: SVGSVGElement, clientX: number, view0: number, view1: number, width: number): number {
  const r = svg.getBoundingClientRect();
  const x = ((clientX - r.left) / Math.max(1, r.width)) * width;
  const f = (x - PAD_L) / (width - PAD_L - PAD_R);
  return view0 + Math.min(1, Math.max(0, f)) * (view1 - view0);
}
const AXIS_Y = 82;
const ROW_Y = [34, 54];
const CURVE_TOP = 6;
const CURVE_BOTTOM = AXIS_Y - 4;
const DRAG_PX = 3;

export interface TimelineHandlers {
  select(index: number): void;
  /** A marker was dragged to a new time (already snapped and clamped). */
  move(index: number, t: number): void;
  /** The playhead is being dragged; `done` on release. */
  scrub(t: number, done: boolean): void;
}

export interface CurvePoint {
  t: number;
  cost: number | null;
}

type Drag =
  | { kind: 'marker'; index: number; startX: number; moved: boolean; pointer: number; t: number }
  | { kind: 'scrub'; pointer: number };

export class Timeline {
  readonly svg: SVGSVGElement;
  private width = 480;
  private duration = 5;
  private dt = 0.001;
  /** The time window shown (zoom: the wheel over the timeline, Shift+wheel pans, double-click fits). */
  private view0 = 0;
  private view1 = 5;
  private onLayout: ((view0: number, view1: number, width: number) => void) | null = null;
  private events: MotionEvent[] = [];
  private selected = -1;
  private armed = false;
  private palette?: PaletteDef;
  private axis: SVGGElement;
  private curve: SVGGElement;
  private sticks: SVGGElement;
  private loopBand: SVGRectElement;
  private loopRange: [number, number] | null = null;
  private controls: { id: string; label: string; steps: number[]; values: number[] }[] = [];
  private stems: SVGGElement;
  private markers: SVGGElement;
  private playhead: SVGGElement;
  private progress: SVGRectElement;
  private simulated: SVGRectElement;
  private dragLabel: SVGTextElement;
  private time = 0;
  private playheadX = NaN;
  private takeEnd = 0;
  private curvePoints: CurvePoint[] | null = null;
  private curveBest: number | undefined;
  private curveEvent = -1;
  private drag: Drag | null = null;
  private enabled = true;

  constructor(
    private readonly host: HTMLElement,
    private readonly on: TimelineHandlers,
  ) {
    this.svg = svg('svg', { class: 'timeline-svg', height: HEIGHT, role: 'group', 'aria-label': 'Timeline of recorded events: drag markers to retime them, drag elsewhere to scrub' });
    svg('rect', { class: 'timeline-bg', x: 0, y: 0, width: '100%', height: HEIGHT }, this.svg);
    this.simulated = svg('rect', { class: 'timeline-simulated', x: PAD_L, y: AXIS_Y - 1, height: 2, width: 0 }, this.svg);
    this.progress = svg('rect', { class: 'timeline-progress', x: PAD_L, y: AXIS_Y - 3, height: 6, width: 0, rx: 3 }, this.svg);
    this.axis = svg('g', { class: 'timeline-axis' }, this.svg);
    this.loopBand = svg('rect', { class: 'timeline-loop', x: 0, y: 2, width: 0, height: AXIS_Y - 2, 'pointer-events': 'none', visibility: 'hidden' }, this.svg);
    this.sticks = svg('g', { class: 'timeline-controls', 'pointer-events': 'none' }, this.svg);
    this.curve = svg('g', { class: 'timeline-curve' }, this.svg);
    this.stems = svg('g', { class: 'timeline-stems', 'pointer-events': 'none' }, this.svg);
    this.markers = svg('g', { class: 'timeline-markers' }, this.svg);
    // The playhead is a keyboard slider: focused, the arrows step frames, Home and End go to the
    // ends (the page's transport keys); it reads its time out.
    this.playhead = svg('g', {
      class: 'timeline-playhead', 'pointer-events': 'none', tabindex: 0, role: 'slider', 'aria-label': 'Playhead',
      'aria-valuemin': 0, 'aria-valuemax': 5, 'aria-valuenow': 0, 'aria-valuetext': '0.000 s',
    }, this.svg);
    svg('line', { x1: 0, x2: 0, y1: 4, y2: AXIS_Y + 6 }, this.playhead);
    svg('path', { d: 'M -5 0 L 5 0 L 0 7 Z' }, this.playhead);
    this.playhead.addEventListener('focus', () => this.announceTime());
    this.dragLabel = svgText('', { class: 'timeline-drag-label', x: 0, y: 12, 'text-anchor': 'middle', 'pointer-events': 'none' }, this.svg);
    host.appendChild(this.svg);
    this.svg.addEventListener('pointerdown', (ev) => this.pointerDown(ev));
    this.svg.addEventListener('pointermove', (ev) => this.pointerMove(ev));
    this.svg.addEventListener('pointerup', (ev) => this.pointerUp(ev, false));
    this.svg.addEventListener('pointercancel', (ev) => this.pointerUp(ev, true));
    this.svg.addEventListener('wheel', (ev) => {
      ev.preventDefault();
      const d = ev.deltaY || ev.deltaX;
      if (ev.shiftKey || Math.abs(ev.deltaX) > Math.abs(ev.deltaY)) this.zoom(1, 0, (Math.sign(d) * (this.view1 - this.view0)) / 8);
      else this.zoom(d < 0 ? 0.8 : 1.25, this.tOf(ev.clientX));
    }, { passive: false });
    this.svg.addEventListener('dblclick', () => this.zoom(Infinity, 0));
    new ResizeObserver(() => this.layout()).observe(host);
    this.layout();
  }

  setPalette(palette: PaletteDef): void {
    this.palette = palette;
  }

  setDuration(seconds: number, dt: number): void {
    this.duration = Math.max(0.1, seconds);
    this.dt = dt;
    this.view0 = 0;
    this.view1 = this.duration;
    this.playhead.setAttribute('aria-valuemax', this.duration.toFixed(3));
    this.layout();
  }

  setEnabled(enabled: boolean): void {
    this.enabled = enabled;
    this.svg.classList.toggle('disabled', !enabled);
  }

  /** How far the take is simulated (s): the playhead can be scrubbed up to here. */
  setTakeEnd(t: number): void {
    if (t === this.takeEnd) return;
    this.takeEnd = t;
    this.simulated.setAttribute('width', Math.max(0, this.xOf(t) - PAD_L).toFixed(1));
  }

  setEvents(events: readonly MotionEvent[], selected: number, armed: boolean): void {
    if (this.drag?.kind === 'marker') this.drag = null;
    this.events = events.map((e) => ({ ...e }));
    this.selected = selected;
    this.armed = armed;
    this.drawMarkers();
  }

  setSelected(index: number, armed: boolean): void {
    this.selected = index;
    this.armed = armed;
    for (const m of this.markers.children) {
      const mine = Number(m.getAttribute('data-index')) === index;
      m.classList.toggle('selected', mine);
      m.classList.toggle('armed', mine && armed);
    }
  }

  /** The optimization's samples as a curve over their times (null clears it). */
  setCurve(points: CurvePoint[] | null, bestT?: number, eventIndex = -1): void {
    this.curvePoints = points && points.map((p) => ({ ...p }));
    this.curveBest = bestT;
    this.curveEvent = eventIndex;
    this.drawCurve();
  }

  /** The loop range (s), drawn as a band; null hides it. */
  setLoop(from: number | null, to: number | null): void {
    this.loopRange = from === null || to === null ? null : [from, to];
    this.drawLoop();
  }

  private drawLoop(): void {
    const r = this.loopRange;
    this.loopBand.setAttribute('visibility', r ? 'visible' : 'hidden');
    if (!r) return;
    const x0 = this.xOf(r[0]), x1 = this.xOf(r[1]);
    this.loopBand.setAttribute('x', x0.toFixed(1));
    this.loopBand.setAttribute('width', Math.max(1, x1 - x0).toFixed(1));
    this.loopBand.setAttribute('data-from', r[0].toFixed(3));
    this.loopBand.setAttribute('data-to', r[1].toFixed(3));
  }

  /** The take's recorded controls in the file form (controlTrack.ts: per channel id, [steps since
   *  the previous change, value] pairs), drawn per channel of the palette; null clears them. */
  setControls(controls: Readonly<Record<string, number[]>> | null, channels: readonly ChannelDef[]): void {
    this.controls = channels.map((c) => ({ id: c.id, label: c.label, steps: [] as number[], values: [] as number[] }));
    // The worker checked the track; ControlTrack reads the file form once, merged by step.
    const track = controls ? ControlTrack.fromJson('take', controls, channels.map((c) => c.id)) : null;
    for (let i = 0; track && i < track.length; i++) {
      const c = this.controls[track.channel(i)];
      c.steps.push(track.step(i));
      c.values.push(track.value(i) / CONTROL_SCALE);
    }
    this.controls = this.controls.filter((c) => c.steps.length > 0);
    this.drawControls();
  }

  get hasCurve(): boolean {
    return this.curvePoints !== null;
  }

  setTime(t: number): void {
    this.time = t;
    const x = Math.round(this.xOf(t) * 10) / 10;
    if (x === this.playheadX) return;
    this.playheadX = x;
    this.playhead.setAttribute('transform', `translate(${x.toFixed(1)} 0)`);
    // Read out only while it has the focus (no strings built per frame otherwise).
    if (document.activeElement === this.playhead) this.announceTime();
    this.progress.setAttribute('width', Math.max(0, x - PAD_L).toFixed(1));
  }

  private announceTime(): void {
    this.playhead.setAttribute('aria-valuenow', this.time.toFixed(3));
    this.playhead.setAttribute('aria-valuetext', `${this.time.toFixed(3)} s`);
  }

  private xOf(t: number): number {
    return timeToX(t, this.view0, this.view1, this.width);
  }

  /** Inside the window shown (a marker outside it is not drawn). */
  private shown(t: number): boolean {
    return t >= this.view0 - 1e-9 && t <= this.view1 + 1e-9;
  }

  private tOf(clientX: number): number {
    return clientXToTime(this.svg, clientX, this.view0, this.view1, this.width);
  }

  /** Calls `follow` now and after every layout with the time window shown and the width (the plot
   *  panel under the timeline keeps to the same times). */
  followLayout(follow: (view0: number, view1: number, width: number) => void): void {
    this.onLayout = follow;
    follow(this.view0, this.view1, this.width);
  }

  /** Lays the timeline out again at its host's width (a panel beside it opened or closed). */
  relayout(): void {
    this.layout();
  }

  /** Zooms by `factor` (< 1: in) about take time `at`, or pans by `pan` s; never past the take's ends
   *  nor closer than 50 steps. */
  zoom(factor: number, at: number, pan = 0): void {
    const min = Math.min(this.duration, 50 * this.dt);
    let span = Math.min(this.duration, Math.max(min, (this.view1 - this.view0) * factor));
    if (pan !== 0) span = this.view1 - this.view0;
    const f = (at - this.view0) / (this.view1 - this.view0 || 1);
    let v0 = pan !== 0 ? this.view0 + pan : at - f * span;
    v0 = Math.min(this.duration - span, Math.max(0, v0));
    if (v0 === this.view0 && v0 + span === this.view1) return;
    this.view0 = v0;
    this.view1 = v0 + span;
    this.svg.setAttribute('data-view', `${this.view0.toFixed(3)} ${this.view1.toFixed(3)}`);
    this.layout();
  }

  /** Clamps a new time of event i between its neighbours' times (the order is kept). */
  clampTime(i: number, t: number): number {
    return clampEventTime(this.events, i, t, this.dt, this.duration);
  }

  private layout(): void {
    this.width = Math.max(200, this.host.clientWidth || 480);
    this.onLayout?.(this.view0, this.view1, this.width);
    this.svg.setAttribute('viewBox', `0 0 ${this.width} ${HEIGHT}`);
    this.svg.setAttribute('width', String(this.width));
    this.drawAxis();
    this.drawLoop();
    this.drawControls();
    this.drawCurve();
    this.drawMarkers();
    const end = this.takeEnd;
    this.takeEnd = NaN;
    this.setTakeEnd(end);
    this.playheadX = NaN;
    this.setTime(this.time);
  }

  private drawAxis(): void {
    this.axis.replaceChildren();
    svg('line', { class: 'axis-line', x1: PAD_L, x2: this.width - PAD_R, y1: AXIS_Y, y2: AXIS_Y }, this.axis);
    const span = this.width - PAD_L - PAD_R;
    // Major ticks at a step leaving >= 48 px between labels; minor ticks at fifths or quarters.
    const steps = [0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 30, 60];
    const window = this.view1 - this.view0;
    const major = steps.find((s) => (s / window) * span >= 48) ?? 60;
    const minor = major / (major === 2 || major === 0.2 || major === 20 || major === 0.02 ? 4 : 5);
    const k0 = Math.ceil(this.view0 / minor - 1e-9);
    for (let k = k0; k * minor <= this.view1 + 1e-9; k++) {
      const t = k * minor;
      const x = this.xOf(t);
      const isMajor = Math.abs(t / major - Math.round(t / major)) < 1e-6;
      svg('line', { class: isMajor ? 'tick major' : 'tick', x1: x, x2: x, y1: AXIS_Y, y2: AXIS_Y + (isMajor ? 7 : 4) }, this.axis);
      if (isMajor) svgText(`${Number(t.toFixed(3))}${k === k0 ? ' s' : ''}`, { class: 'tick-label', x, y: AXIS_Y + 18, 'text-anchor': 'middle' }, this.axis);
    }
  }

  private drawCurve(): void {
    this.curve.replaceChildren();
    const pts = this.curvePoints;
    if (!pts || pts.length === 0) {
      this.curve.removeAttribute('data-event');
      return;
    }
    this.curve.setAttribute('data-event', String(this.curveEvent));
    const costs = pts.map((p) => p.cost).filter((c): c is number => c !== null);
    const lo = costs.length ? Math.min(...costs) : 0;
    const hi = costs.length ? Math.max(...costs) : 1;
    const yOf = (c: number) => CURVE_BOTTOM - ((c - lo) / (hi - lo || 1)) * (CURVE_BOTTOM - CURVE_TOP);
    // Line segments between consecutive valid samples (a gap where a sample had no cost).
    let run: string[] = [];
    const flush = () => {
      if (run.length > 1) svg('polyline', { class: 'curve-line', points: run.join(' ') }, this.curve);
      run = [];
    };
    for (const p of pts) {
      if (p.cost === null || !this.shown(p.t)) {
        flush();
        continue;
      }
      run.push(`${this.xOf(p.t).toFixed(1)},${yOf(p.cost).toFixed(1)}`);
    }
    flush();
    for (const p of pts) {
      if (!this.shown(p.t)) continue;
      const best = this.curveBest !== undefined && p.t === this.curveBest;
      const c = svg('circle', {
        class: 'curve-point' + (p.cost === null ? ' invalid' : '') + (best ? ' best' : ''),
        cx: this.xOf(p.t).toFixed(1), cy: (p.cost === null ? CURVE_BOTTOM : yOf(p.cost)).toFixed(1), r: best ? 3.5 : 2,
        'data-t': p.t, 'data-cost': p.cost === null ? '' : p.cost,
      }, this.curve);
      if (best) c.setAttribute('data-best', 'true');
      svg('title', {}, c).textContent = p.cost === null ? `t ${p.t.toFixed(3)} s: no cost (invalid, or no entry)` : `t ${p.t.toFixed(3)} s: cost ${p.cost.toFixed(4)}`;
    }
  }

  /** Each channel's value in force at every pixel column (a held value until its next change):
   *  a line as wide as the timeline, however many changes the run has. */
  private drawControls(): void {
    this.sticks.replaceChildren();
    if (this.controls.length === 0) return;
    const mid = (CURVE_TOP + CURVE_BOTTOM) / 2, half = (CURVE_BOTTOM - CURVE_TOP) / 2;
    svg('line', { class: 'control-zero', x1: PAD_L, x2: this.width - PAD_R, y1: mid, y2: mid }, this.sticks);
    const x0 = PAD_L, x1 = this.width - PAD_R;
    const stepsPerPx = (this.view1 - this.view0) / this.dt / Math.max(1, x1 - x0);
    const step0 = this.view0 / this.dt;
    this.controls.forEach((c, n) => {
      const pts: string[] = [];
      let k = 0, v = 0;
      for (let x = x0; x <= x1; x++) {
        const step = step0 + (x - x0) * stepsPerPx;
        while (k < c.steps.length && c.steps[k] <= step) v = c.values[k++];
        pts.push(`${x},${(mid - v * half).toFixed(1)}`);
        if (k >= c.steps.length && step > c.steps[c.steps.length - 1]) {
          pts.push(`${x1},${(mid - v * half).toFixed(1)}`);
          break;
        }
      }
      const line = svg('polyline', { class: `control-line channel-${n}`, points: pts.join(' '), 'data-channel': c.id, 'data-changes': c.steps.length }, this.sticks);
      svg('title', {}, line).textContent = `${c.label}: the recorded stick, -1 (bottom) to +1 (top)`;
      svgText(c.label, { class: `control-label channel-${n}`, x: x1 - 2, y: CURVE_TOP + 2 + n * 9, 'text-anchor': 'end', 'dominant-baseline': 'hanging' }, this.sticks);
    });
  }

  private drawMarkers(): void {
    this.markers.replaceChildren();
    this.stems.replaceChildren();
    const lastX = [-Infinity, -Infinity];
    this.events.forEach((e, i) => {
      if (!this.shown(e.t)) return; // zoomed: outside the window
      const idx = this.palette ? this.palette.actions.findIndex((a) => a.id === e.action) : -1;
      const action = idx >= 0 ? this.palette!.actions[idx] : undefined;
      const color = actionColor(idx);
      const x = this.xOf(e.t);
      const label = shortLabel(action?.label ?? e.action);
      const w = Math.max(18, label.length * 7 + 8);
      // Alternate rows when chips would collide.
      const row = x - lastX[0] >= w + 4 ? 0 : x - lastX[1] >= w + 4 ? 1 : 0;
      lastX[row] = x;
      const y = ROW_Y[row];
      const sel = i === this.selected;
      svg('line', { class: 'marker-stem' + (sel ? ' selected' : ''), x1: x, x2: x, y1: y + 7, y2: AXIS_Y, stroke: color }, this.stems);
      const g = svg('g', {
        class: 'marker' + (sel ? ' selected' : '') + (sel && this.armed ? ' armed' : ''),
        'data-index': i, 'data-action': e.action, 'data-t': e.t, 'data-x': e.x, 'data-y': e.y,
        tabindex: 0, role: 'button',
        'aria-label': `${action?.label ?? e.action} at ${e.t.toFixed(3)} s, x ${e.x.toFixed(2)}, y ${e.y.toFixed(2)}`,
      }, this.markers);
      svg('rect', { class: 'marker-hit', x: x - w / 2 - 3, y: y - 11, width: w + 6, height: 21 }, g);
      svg('rect', { class: 'marker-chip', x: x - w / 2, y: y - 8, width: w, height: 15, rx: 4, fill: color }, g);
      svgText(label, { class: 'marker-label', x, y: y + 3.5, 'text-anchor': 'middle' }, g);
      svg('title', {}, g).textContent = `${action?.label ?? e.action} — t ${e.t.toFixed(3)} s, x ${e.x.toFixed(2)}, y ${e.y.toFixed(2)}\nclick to select · drag to retime`;
      g.addEventListener('keydown', (ev) => {
        if (ev.key === 'Enter') {
          ev.preventDefault();
          ev.stopPropagation();
          this.on.select(i);
        } else if (ev.key === 'ArrowLeft' || ev.key === 'ArrowRight') {
          ev.preventDefault();
          ev.stopPropagation();
          const d = (ev.key === 'ArrowLeft' ? -1 : 1) * (ev.shiftKey ? 10 : 1) * this.dt;
          const t = this.clampTime(i, this.events[i].t + d);
          if (t !== this.events[i].t) this.on.move(i, t);
        }
      });
    });
  }

  private markerIndexAt(target: EventTarget | null): number {
    const el = target instanceof Element ? target.closest('.marker') : null;
    return el ? Number(el.getAttribute('data-index')) : -1;
  }

  private pointerDown(ev: PointerEvent): void {
    if (ev.button !== 0 || !this.enabled) return;
    ev.preventDefault();
    const i = this.markerIndexAt(ev.target);
    this.svg.setPointerCapture(ev.pointerId);
    if (i >= 0) {
      this.drag = { kind: 'marker', index: i, startX: ev.clientX, moved: false, pointer: ev.pointerId, t: this.events[i].t };
      (ev.target as Element).closest<SVGGElement>('.marker')?.focus({ preventScroll: true });
    } else {
      this.drag = { kind: 'scrub', pointer: ev.pointerId };
      this.on.scrub(this.tOf(ev.clientX), false);
    }
  }

  private pointerMove(ev: PointerEvent): void {
    const d = this.drag;
    if (!d || d.pointer !== ev.pointerId) return;
    if (d.kind === 'scrub') {
      this.on.scrub(this.tOf(ev.clientX), false);
      return;
    }
    if (!d.moved && Math.abs(ev.clientX - d.startX) < DRAG_PX) return;
    if (!d.moved) this.on.select(d.index);
    d.moved = true;
    const t = this.clampTime(d.index, this.tOf(ev.clientX));
    if (t !== this.events[d.index].t) {
      this.events[d.index].t = t;
      this.drawMarkers();
      this.svg.classList.add('dragging');
    }
    this.dragLabel.textContent = `${t.toFixed(3)} s`;
    this.dragLabel.setAttribute('x', this.xOf(t).toFixed(1));
  }

  private pointerUp(ev: PointerEvent, cancelled: boolean): void {
    const d = this.drag;
    if (!d || d.pointer !== ev.pointerId) return;
    this.drag = null;
    this.svg.classList.remove('dragging');
    this.dragLabel.textContent = '';
    if (this.svg.hasPointerCapture(ev.pointerId)) this.svg.releasePointerCapture(ev.pointerId);
    if (d.kind === 'scrub') {
      this.on.scrub(this.tOf(ev.clientX), true);
      return;
    }
    const e = this.events[d.index];
    if (!d.moved) this.on.select(d.index);
    else if (cancelled || !e) {
      if (e) e.t = d.t;
      this.drawMarkers();
    } else if (e.t !== d.t) this.on.move(d.index, e.t);
  }
}
