// The timeline under the palette: a 0..duration axis with ticks, one marker per recorded event
// (coloured per action, with a short label), and a playhead at the current simulation time.
// Clicking a marker selects its event (the palette then shows that event's cross-hairs).
// Each marker carries data-action, data-t, data-x, data-y (and data-index) for tools and tests.
import type { MotionEvent } from '../model/motion';
import type { PaletteDef } from '../model/palette';
import { actionColor, shortLabel, svg, svgText } from './svg';

const HEIGHT = 92;
const PAD_L = 14;
const PAD_R = 14;
const AXIS_Y = 70;
const ROW_Y = [22, 40];

export class Timeline {
  readonly svg: SVGSVGElement;
  private width = 480;
  private duration = 5;
  private events: MotionEvent[] = [];
  private selected = -1;
  private palette?: PaletteDef;
  private axis: SVGGElement;
  private markers: SVGGElement;
  private playhead: SVGGElement;
  private progress: SVGRectElement;
  private time = 0;
  private playheadX = NaN;

  constructor(
    private readonly host: HTMLElement,
    private readonly onSelect: (index: number) => void,
  ) {
    this.svg = svg('svg', { class: 'timeline-svg', height: HEIGHT, role: 'group', 'aria-label': 'Timeline of recorded events' });
    this.progress = svg('rect', { class: 'timeline-progress', x: PAD_L, y: AXIS_Y - 3, height: 6, width: 0, rx: 3 }, this.svg);
    this.axis = svg('g', { class: 'timeline-axis' }, this.svg);
    this.markers = svg('g', { class: 'timeline-markers' }, this.svg);
    this.playhead = svg('g', { class: 'timeline-playhead', 'pointer-events': 'none' }, this.svg);
    svg('line', { x1: 0, x2: 0, y1: 8, y2: AXIS_Y + 6 }, this.playhead);
    svg('path', { d: 'M -5 4 L 5 4 L 0 11 Z' }, this.playhead);
    host.appendChild(this.svg);
    new ResizeObserver(() => this.layout()).observe(host);
    this.layout();
  }

  setPalette(palette: PaletteDef): void {
    this.palette = palette;
  }

  setDuration(seconds: number): void {
    this.duration = Math.max(0.1, seconds);
    this.layout();
  }

  setEvents(events: readonly MotionEvent[], selected: number): void {
    this.events = events.map((e) => ({ ...e }));
    this.selected = selected;
    this.drawMarkers();
  }

  setSelected(index: number): void {
    this.selected = index;
    for (const m of this.markers.children) m.classList.toggle('selected', Number(m.getAttribute('data-index')) === index);
  }

  setTime(t: number): void {
    this.time = t;
    const x = Math.round(this.xOf(t) * 10) / 10;
    if (x === this.playheadX) return;
    this.playheadX = x;
    this.playhead.setAttribute('transform', `translate(${x.toFixed(1)} 0)`);
    this.progress.setAttribute('width', Math.max(0, x - PAD_L).toFixed(1));
  }

  private xOf(t: number): number {
    const f = Math.min(1, Math.max(0, t / this.duration));
    return PAD_L + f * (this.width - PAD_L - PAD_R);
  }

  private layout(): void {
    this.width = Math.max(200, this.host.clientWidth || 480);
    this.svg.setAttribute('viewBox', `0 0 ${this.width} ${HEIGHT}`);
    this.svg.setAttribute('width', String(this.width));
    this.drawAxis();
    this.drawMarkers();
    this.playheadX = NaN;
    this.setTime(this.time);
  }

  private drawAxis(): void {
    this.axis.replaceChildren();
    svg('line', { class: 'axis-line', x1: PAD_L, x2: this.width - PAD_R, y1: AXIS_Y, y2: AXIS_Y }, this.axis);
    const span = this.width - PAD_L - PAD_R;
    // Major ticks at a step leaving >= 48 px between labels; minor ticks at fifths or halves.
    const steps = [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 30, 60];
    const major = steps.find((s) => (s / this.duration) * span >= 48) ?? 60;
    const minor = major / (major === 2 || major === 0.2 || major === 20 ? 4 : 5);
    for (let k = 0; k * minor <= this.duration + 1e-9; k++) {
      const t = k * minor;
      const x = this.xOf(t);
      const isMajor = Math.abs(t / major - Math.round(t / major)) < 1e-6;
      svg('line', { class: isMajor ? 'tick major' : 'tick', x1: x, x2: x, y1: AXIS_Y, y2: AXIS_Y + (isMajor ? 7 : 4) }, this.axis);
      if (isMajor) svgText(`${Number(t.toFixed(2))}${k === 0 ? ' s' : ''}`, { class: 'tick-label', x, y: AXIS_Y + 18, 'text-anchor': 'middle' }, this.axis);
    }
  }

  private drawMarkers(): void {
    this.markers.replaceChildren();
    const lastX = [-Infinity, -Infinity];
    this.events.forEach((e, i) => {
      const idx = this.palette ? this.palette.actions.findIndex((a) => a.id === e.action) : -1;
      const action = idx >= 0 ? this.palette!.actions[idx] : undefined;
      const color = actionColor(idx);
      const x = this.xOf(e.t);
      // Alternate rows when labels would collide.
      const row = x - lastX[0] >= 30 ? 0 : x - lastX[1] >= 30 ? 1 : 0;
      lastX[row] = x;
      const y = ROW_Y[row];
      const g = svg('g', {
        class: 'marker' + (i === this.selected ? ' selected' : ''),
        'data-index': i, 'data-action': e.action, 'data-t': e.t, 'data-x': e.x, 'data-y': e.y,
        tabindex: 0, role: 'button',
        'aria-label': `${action?.label ?? e.action} at ${e.t.toFixed(3)} s, x ${e.x.toFixed(2)}, y ${e.y.toFixed(2)}`,
      }, this.markers);
      svg('line', { class: 'marker-stem', x1: x, x2: x, y1: y + 7, y2: AXIS_Y, stroke: color }, g);
      svg('rect', { class: 'marker-hit', x: x - 14, y: y - 9, width: 28, height: AXIS_Y - y + 10 }, g);
      const label = shortLabel(action?.label ?? e.action);
      const w = Math.max(18, label.length * 7 + 8);
      svg('rect', { class: 'marker-chip', x: x - w / 2, y: y - 8, width: w, height: 15, rx: 4, fill: color }, g);
      svgText(label, { class: 'marker-label', x, y: y + 3.5, 'text-anchor': 'middle' }, g);
      svg('title', {}, g).textContent = `${action?.label ?? e.action} — t ${e.t.toFixed(3)} s, x ${e.x.toFixed(2)}, y ${e.y.toFixed(2)}`;
      const pick = (ev: Event) => {
        ev.stopPropagation();
        this.onSelect(i);
      };
      g.addEventListener('click', pick);
      g.addEventListener('keydown', (ev) => {
        if (ev.key === 'Enter') pick(ev);
      });
    });
  }
}
