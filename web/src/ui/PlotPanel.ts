// The plot panel under the timeline: one series of the take's probe track (analysis/probeTrack.ts)
// against time, on the timeline's own time window (its zoom and margins), with a playhead:
// - "Somersault and twist": degrees turned by the trunk since the start (solid, dashed);
// - "Cost": the sport's cost as it builds up through the run;
// - each dof: its angle (solid) against the PD target it is driven to (dashed), in degrees.
// Curves are drawn once per track, series or zoom; playing moves the playhead line only. A press or
// drag on the plot scrubs the playhead, as on the timeline above it.
// The plot carries data-series, data-points and (per curve) data-min / data-max for tools and tests.
import type { ProbeTrack } from '../analysis/probeTrack';
import { clientXToTime, PAD_L, PAD_R, timeToX } from './Timeline';
import { svg, svgText } from './svg';

const HEIGHT = 96;
const TOP = 12;
const BOTTOM = HEIGHT - 10;
const DEG = 180 / Math.PI;

interface Curve {
  label: string;
  values: (j: number) => number;
  dashed: boolean;
}

export class PlotPanel {
  readonly svg: SVGSVGElement;
  private track: ProbeTrack | null = null;
  private dofNames: string[] = [];
  private series = 'turns';
  private view0 = 0;
  private view1 = 5;
  private width = 480;
  private time = 0;
  private readonly curves: SVGGElement;
  private readonly playhead: SVGLineElement;
  private readonly note: SVGTextElement;
  private playheadX = NaN;

  constructor(private readonly host: HTMLElement, private readonly picker: HTMLSelectElement,
    scrub: (t: number, done: boolean) => void) {
    this.svg = svg('svg', { class: 'plot', height: HEIGHT, role: 'img', 'aria-label': 'Plot of the take' }, host);
    svg('rect', { class: 'plot-bg', x: 0, y: 0, width: '100%', height: HEIGHT }, this.svg);
    this.curves = svg('g', {}, this.svg);
    this.playhead = svg('line', { class: 'plot-playhead', x1: PAD_L, x2: PAD_L, y1: 2, y2: HEIGHT - 2 }, this.svg);
    this.note = svgText('', { class: 'plot-note', x: PAD_L + 4, y: HEIGHT / 2 }, this.svg);
    const tAt = (ev: PointerEvent) => clientXToTime(this.svg, ev.clientX, this.view0, this.view1, this.width);
    this.svg.addEventListener('pointerdown', (ev) => {
      this.svg.setPointerCapture(ev.pointerId);
      scrub(tAt(ev), false);
    });
    this.svg.addEventListener('pointermove', (ev) => {
      if (this.svg.hasPointerCapture(ev.pointerId)) scrub(tAt(ev), false);
    });
    this.svg.addEventListener('pointerup', (ev) => {
      if (!this.svg.hasPointerCapture(ev.pointerId)) return;
      this.svg.releasePointerCapture(ev.pointerId);
      scrub(tAt(ev), true);
    });
    picker.addEventListener('change', () => {
      this.series = picker.value;
      this.draw();
    });
    this.setDofs([]);
  }

  /** The scene's dofs ("hip_l.flex"), each a series beside the turns and the cost. */
  setDofs(names: readonly string[]): void {
    this.dofNames = [...names];
    const options: [string, string][] = [['turns', 'Somersault and twist'], ['cost', 'Cost through time'], ...names.map((n, i): [string, string] => [`dof:${i}`, `${n}: angle and target`])];
    this.picker.replaceChildren(...options.map(([value, text]) => {
      const o = document.createElement('option');
      o.value = value;
      o.textContent = text;
      return o;
    }));
    if (!options.some(([v]) => v === this.series)) this.series = 'turns';
    this.picker.value = this.series;
    this.draw();
  }

  setTrack(track: ProbeTrack | null): void {
    this.track = track;
    this.draw();
  }

  /** The timeline's time window and width (Timeline.onLayout). */
  setView(view0: number, view1: number, width: number): void {
    this.view0 = view0;
    this.view1 = view1;
    this.width = width;
    this.draw();
  }

  /** Moves the playhead (nothing else is redrawn). */
  setTime(t: number): void {
    this.time = t;
    const x = Math.round(this.xOf(t) * 2) / 2;
    if (x === this.playheadX) return;
    this.playheadX = x;
    this.playhead.setAttribute('x1', String(x));
    this.playhead.setAttribute('x2', String(x));
  }

  private xOf(t: number): number {
    return timeToX(t, this.view0, this.view1, this.width);
  }

  private curvesOf(track: ProbeTrack): Curve[] {
    if (this.series === 'turns')
      return [
        { label: 'somersault', values: (j) => track.somersault[j], dashed: false },
        { label: 'twist', values: (j) => track.twist[j], dashed: true },
      ];
    if (this.series === 'cost') return [{ label: 'cost', values: (j) => track.cost[j], dashed: false }];
    const d = Number(this.series.slice(4));
    return [
      { label: `${this.dofNames[d]} angle`, values: (j) => track.dofAngles[j * track.dofs + d] * DEG, dashed: false },
      { label: 'target', values: (j) => track.dofTargets[j * track.dofs + d] * DEG, dashed: true },
    ];
  }

  private draw(): void {
    this.svg.setAttribute('viewBox', `0 0 ${this.width} ${HEIGHT}`);
    this.svg.setAttribute('width', String(this.width));
    this.svg.setAttribute('data-series', this.series);
    this.curves.replaceChildren();
    this.playheadX = NaN;
    this.setTime(this.time);
    const track = this.track;
    this.note.textContent = track ? '' : 'Computing the plot…';
    if (!track) {
      this.svg.setAttribute('data-points', '0');
      return;
    }
    const curves = this.curvesOf(track);
    // One scale for the curves of a series (angle and target are comparable), from what is in view.
    const j0 = Math.max(0, Math.floor(this.view0 / track.every)), j1 = Math.min(track.samples - 1, Math.ceil(this.view1 / track.every));
    let lo = Infinity, hi = -Infinity;
    for (const c of curves)
      for (let j = j0; j <= j1; j++) {
        const v = c.values(j);
        if (Number.isFinite(v)) {
          lo = Math.min(lo, v);
          hi = Math.max(hi, v);
        }
      }
    if (!(hi >= lo)) {
      this.note.textContent = this.series === 'cost' ? 'No cost in this take (yet): the sport has not started counting it.' : 'Nothing to plot.';
      this.svg.setAttribute('data-points', '0');
      return;
    }
    if (hi - lo < 1e-6) {
      hi += 0.5;
      lo -= 0.5;
    }
    const yOf = (v: number) => BOTTOM - ((v - lo) / (hi - lo)) * (BOTTOM - TOP);
    if (lo < 0 && hi > 0) svg('line', { class: 'plot-zero', x1: PAD_L, x2: this.width - PAD_R, y1: yOf(0).toFixed(1), y2: yOf(0).toFixed(1) }, this.curves);
    // At most about one point per pixel.
    const stride = Math.max(1, Math.floor((j1 - j0) / Math.max(1, this.width - PAD_L - PAD_R)));
    let points = 0;
    curves.forEach((c, k) => {
      const parts: string[] = [];
      let run: string[] = [];
      for (let j = j0; j <= j1; j += stride) {
        const v = c.values(j);
        if (!Number.isFinite(v)) {
          if (run.length > 1) parts.push(run.join(' '));
          run = [];
          continue;
        }
        run.push(`${this.xOf(j * track.every).toFixed(1)},${yOf(v).toFixed(1)}`);
      }
      if (run.length > 1) parts.push(run.join(' '));
      for (const p of parts) {
        svg('polyline', { class: `plot-line plot-line-${k}${c.dashed ? ' plot-dashed' : ''}`, points: p, 'data-label': c.label }, this.curves);
        points += p.split(' ').length;
      }
    });
    this.svg.setAttribute('data-points', String(points));
    this.svg.setAttribute('data-min', lo.toFixed(3));
    this.svg.setAttribute('data-max', hi.toFixed(3));
    const unit = this.series === 'cost' ? '' : '°';
    svgText(`${fmt(hi)}${unit}`, { class: 'plot-scale', x: this.width - PAD_R - 2, y: TOP - 2, 'text-anchor': 'end' }, this.curves);
    svgText(`${fmt(lo)}${unit}`, { class: 'plot-scale', x: this.width - PAD_R - 2, y: BOTTOM + 9, 'text-anchor': 'end' }, this.curves);
    svgText(curves.map((c) => (c.dashed ? `- - ${c.label}` : `— ${c.label}`)).join('   '), { class: 'plot-legend', x: PAD_L + 2, y: TOP - 2 }, this.curves);
  }
}

function fmt(v: number): string {
  return Math.abs(v) >= 100 ? v.toFixed(0) : Math.abs(v) >= 1 ? v.toFixed(1) : v.toFixed(3);
}
