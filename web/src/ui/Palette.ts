// The action palette (Zhao & van de Panne 2005, section 3.1): one virtual button per action,
// `columns` to a row. Where a button is pressed sets the action's two parameters:
//
//   x = (pointer x - button left) / button width     0 at the LEFT edge,   1 at the right edge
//   y = (button bottom - pointer y) / button height  0 at the BOTTOM edge, 1 at the top edge
//
// so the x-parameter's label runs along the bottom edge and the y-parameter's along the left edge.
// Red cross-hairs show (x, y) of the selected event (the latest press, or a marker clicked on the
// timeline) inside its action's button. A press inside the button of an event selected on the
// timeline (or a Shift+press) changes that event's (x, y) instead of recording a new one (paper,
// section 3.2: offline adjustment); the App decides, the palette reports the Shift key.
// Everything is built with createElementNS/textContent.
import type { MotionEvent } from '../model/motion';
import type { ActionDef, PaletteDef } from '../model/palette';
import { axisUnits } from './axisUnits';
import { actionColor, svg, svgText, wrapText } from './svg';

const GAP = 8;
/** The narrowest a button is drawn (CSS px): a narrow panel (a phone) gets fewer columns. */
const MIN_BUTTON_PX = 110;
/** A panel narrower than this (CSS px: a phone) draws two columns of roomy buttons. */
const ROOMY_BELOW_PX = 460;

/**
 * A button's drawing, in SVG units (about CSS px at the panel's usual width): its size, the strips
 * for the axis labels, and per text its font size (px), characters per line and line height.
 */
interface Layout {
  bw: number;
  bh: number;
  left: number;
  bottom: number;
  label: { size: number; chars: number; line: number };
  note: { size: number; chars: number; line: number };
  axis: { size: number; xChars: number; yChars: number };
}
const COMPACT: Layout = { bw: 124, bh: 100, left: 15, bottom: 15, label: { size: 11.5, chars: 14, line: 14 }, note: { size: 9.5, chars: 21, line: 11 }, axis: { size: 8.5, xChars: 24, yChars: 20 } };
/** Two columns on a phone, every text 12 px or more (as Lighthouse's legible-text audit asks). */
const ROOMY: Layout = { bw: 176, bh: 132, left: 18, bottom: 18, label: { size: 13, chars: 18, line: 16 }, note: { size: 12, chars: 22, line: 14 }, axis: { size: 12, xChars: 23, yChars: 19 } };

export type PressHandler = (action: string, x: number, y: number, shift: boolean) => void;

interface Button {
  action: ActionDef;
  group: SVGGElement;
  pad: SVGRectElement;
}

export class Palette {
  readonly svg: SVGSVGElement;
  private buttons = new Map<string, Button>();
  private cross: SVGGElement;
  private crossH: SVGLineElement;
  private crossV: SVGLineElement;
  private crossDot: SVGCircleElement;
  private hover: SVGGElement;
  private hoverH: SVGLineElement;
  private hoverV: SVGLineElement;
  private readout: HTMLElement;
  private enabled = true;
  private palette?: PaletteDef;
  private columns = 0;
  private layout: Layout = COMPACT;
  private selection: { event: MotionEvent | undefined; armed: boolean } = { event: undefined, armed: false };

  constructor(
    private readonly host: HTMLElement,
    private readonly onPress: PressHandler,
    private readonly onRefused: () => void,
  ) {
    this.svg = svg('svg', { class: 'palette-svg', role: 'group', 'aria-label': 'Action palette' });
    host.appendChild(this.svg);
    this.readout = document.createElement('div');
    this.readout.className = 'palette-readout';
    this.readout.setAttribute('aria-live', 'off');
    host.appendChild(this.readout);
    new ResizeObserver(() => {
      if (this.palette && (this.columnsFor(this.palette) !== this.columns || this.layoutFor() !== this.layout)) this.build(this.palette);
    }).observe(host);

    this.cross = svg('g', { class: 'crosshair', 'pointer-events': 'none' });
    this.crossH = svg('line', { class: 'crosshair-line' }, this.cross);
    this.crossV = svg('line', { class: 'crosshair-line' }, this.cross);
    this.crossDot = svg('circle', { class: 'crosshair-dot', r: 4 }, this.cross);
    this.hover = svg('g', { class: 'hover-guide', 'pointer-events': 'none' });
    this.hoverH = svg('line', {}, this.hover);
    this.hoverV = svg('line', {}, this.hover);
  }

  private layoutFor(): Layout {
    const width = this.host.clientWidth;
    return width && width < ROOMY_BELOW_PX ? ROOMY : COMPACT;
  }

  /** The palette file's columns, fewer where the panel is too narrow for them (at least 2). */
  private columnsFor(palette: PaletteDef): number {
    const most = Math.max(1, Math.min(palette.columns, palette.actions.length));
    const width = this.host.clientWidth;
    if (!width) return most;
    if (width < ROOMY_BELOW_PX) return Math.min(2, most);
    return Math.max(Math.min(2, most), Math.min(most, Math.floor((width + GAP) / (MIN_BUTTON_PX + GAP))));
  }

  build(palette: PaletteDef): void {
    this.svg.replaceChildren();
    this.buttons.clear();
    this.palette = palette;
    const cols = this.columnsFor(palette);
    this.columns = cols;
    const L = this.layout = this.layoutFor();
    const { bw: BW, bh: BH, left: LEFT_STRIP, bottom: BOTTOM_STRIP } = L;
    const rows = Math.ceil(palette.actions.length / cols);
    const width = cols * BW + (cols - 1) * GAP;
    const height = rows * BH + (rows - 1) * GAP;
    this.svg.setAttribute('viewBox', `0 0 ${width} ${height}`);
    this.svg.setAttribute('data-columns', String(cols));

    palette.actions.forEach((action, i) => {
      const col = i % cols;
      const row = Math.floor(i / cols);
      const g = svg('g', {
        class: 'pbutton', transform: `translate(${col * (BW + GAP)} ${row * (BH + GAP)})`,
        'data-action': action.id, tabindex: 0, role: 'button',
        'aria-label': `${action.label}${action.note ? ': ' + action.note : ''}. x: ${axisUnits(action.x)}; y: ${axisUnits(action.y)}`,
      }, this.svg);
      const pad = svg('rect', { class: 'pbutton-face', width: BW, height: BH, rx: 7, 'data-action': action.id }, g);
      // Faint quarter guides inside the parameter area.
      for (const f of [0.25, 0.5, 0.75]) {
        svg('line', { class: 'pbutton-guide', x1: f * BW, x2: f * BW, y1: 4, y2: BH - 4 }, g);
        svg('line', { class: 'pbutton-guide', y1: (1 - f) * BH, y2: (1 - f) * BH, x1: 4, x2: BW - 4 }, g);
      }
      // The action's colour (its markers on the timeline have it too) as a stripe on the top edge.
      svg('rect', { class: 'pbutton-swatch', x: 8, y: 0, width: BW - 16, height: 2.5, rx: 1.25, fill: actionColor(i) }, g);
      const top = 5 + L.label.line;
      const label = wrapText(action.label, L.label.chars, 2);
      label.forEach((line, k) => svgText(line, { class: 'pbutton-label', 'font-size': L.label.size, x: LEFT_STRIP + 4, y: top + k * L.label.line }, g));
      const noteTop = top + label.length * L.label.line + 1;
      wrapText(action.note, L.note.chars, 3).forEach((line, k) =>
        svgText(line, { class: 'pbutton-note', 'font-size': L.note.size, x: LEFT_STRIP + 4, y: noteTop + k * L.note.line }, g));
      // x-parameter along the bottom edge, y-parameter up the left edge.
      svgText(axisText(action.x, L.axis.xChars), { class: 'pbutton-axis', 'font-size': L.axis.size, x: LEFT_STRIP + (BW - LEFT_STRIP) / 2, y: BH - 5, 'text-anchor': 'middle' }, g);
      svgText(axisText(action.y, L.axis.yChars), {
        class: 'pbutton-axis', 'font-size': L.axis.size, x: 0, y: 0, 'text-anchor': 'middle',
        transform: `translate(${LEFT_STRIP - 5} ${(BH - BOTTOM_STRIP) / 2 + 4}) rotate(-90)`,
      }, g);
      svg('title', {}, g).textContent =
        `${action.label}${action.note ? ' — ' + action.note : ''}\nx (left → right): ${axisUnits(action.x)}\ny (bottom → top): ${axisUnits(action.y)}`;

      g.addEventListener('pointerdown', (ev) => {
        if (ev.button !== 0) return;
        ev.preventDefault();
        const { x, y } = this.pressPosition(pad, ev.clientX, ev.clientY);
        this.fire(action.id, x, y, g, ev.shiftKey);
      });
      g.addEventListener('pointermove', (ev) => this.showHover(pad, g, ev.clientX, ev.clientY));
      g.addEventListener('pointerleave', () => {
        this.hover.remove();
        this.readout.textContent = '';
      });
      // Keyboard: the arrows move an aim inside the focused button (Shift: further), shown as the
      // hover guide with its (x, y); Enter presses there.
      const aim = { x: 0.5, y: 0.5 };
      g.addEventListener('keydown', (ev) => {
        const d = ev.shiftKey ? 0.2 : 0.05;
        const move = { ArrowLeft: [-d, 0], ArrowRight: [d, 0], ArrowUp: [0, d], ArrowDown: [0, -d] }[ev.key];
        if (move) {
          ev.preventDefault();
          ev.stopPropagation();
          aim.x = Math.round(Math.min(1, Math.max(0, aim.x + move[0])) * 100) / 100;
          aim.y = Math.round(Math.min(1, Math.max(0, aim.y + move[1])) * 100) / 100;
          this.showAim(g, aim.x, aim.y);
        } else if (ev.key === 'Enter') {
          ev.preventDefault();
          this.fire(action.id, aim.x, aim.y, g, ev.shiftKey);
        }
      });
      g.addEventListener('focus', () => this.showAim(g, aim.x, aim.y));
      g.addEventListener('blur', () => {
        this.hover.remove();
        this.readout.textContent = '';
      });
      this.buttons.set(action.id, { action, group: g, pad });
    });
    // A rebuild (a new palette, or fewer columns to fit) keeps the selection's cross-hairs.
    this.select(this.selection.event, this.selection.armed);
  }

  /** (x, y) in [0,1]^2 of a pointer inside a button: x = 0 left, y = 0 bottom. */
  private pressPosition(pad: SVGRectElement, clientX: number, clientY: number): { x: number; y: number } {
    const r = pad.getBoundingClientRect();
    const clamp = (v: number) => (v < 0 ? 0 : v > 1 ? 1 : v);
    return { x: clamp((clientX - r.left) / r.width), y: clamp((r.bottom - clientY) / r.height) };
  }

  private fire(id: string, x: number, y: number, g: SVGGElement, shift: boolean): void {
    if (!this.enabled) {
      this.onRefused();
      return;
    }
    this.ripple(g, x, y);
    this.onPress(id, x, y, shift);
  }

  private ripple(g: SVGGElement, x: number, y: number): void {
    const c = svg('circle', { class: 'press-ripple', cx: x * this.layout.bw, cy: (1 - y) * this.layout.bh, r: 3 }, g);
    c.addEventListener('animationend', () => c.remove());
    setTimeout(() => c.remove(), 800);
  }

  private showHover(pad: SVGRectElement, g: SVGGElement, clientX: number, clientY: number): void {
    const { x, y } = this.pressPosition(pad, clientX, clientY);
    this.showAim(g, x, y);
  }

  /** The guide lines and the (x, y) readout at a point of button `g`. */
  private showAim(g: SVGGElement, x: number, y: number): void {
    const { bw: BW, bh: BH } = this.layout;
    const px = x * BW;
    const py = (1 - y) * BH;
    setLine(this.hoverH, 2, py, BW - 2, py);
    setLine(this.hoverV, px, 2, px, BH - 2);
    if (this.hover.parentNode !== g) g.appendChild(this.hover);
    this.readout.textContent = `x ${x.toFixed(2)}   y ${y.toFixed(2)}`;
  }

  /** Shows the cross-hairs of an event (or hides them). */
  select(event: MotionEvent | undefined, armed = false): void {
    this.selection = { event, armed };
    const b = event && this.buttons.get(event.action);
    for (const btn of this.buttons.values()) {
      btn.group.classList.toggle('selected', btn === b);
      btn.group.classList.toggle('armed', btn === b && armed);
    }
    this.cross.classList.toggle('armed', armed);
    if (!b || !event) {
      this.cross.remove();
      return;
    }
    const { bw: BW, bh: BH } = this.layout;
    const px = event.x * BW;
    const py = (1 - event.y) * BH;
    setLine(this.crossH, 1, py, BW - 1, py);
    setLine(this.crossV, px, 1, px, BH - 1);
    this.crossDot.setAttribute('cx', String(px));
    this.crossDot.setAttribute('cy', String(py));
    b.group.appendChild(this.cross);
    this.cross.setAttribute('data-x', String(event.x));
    this.cross.setAttribute('data-y', String(event.y));
    this.cross.setAttribute('data-action', event.action);
  }

  setEnabled(enabled: boolean): void {
    this.enabled = enabled;
    this.svg.classList.toggle('disabled', !enabled);
  }
}

function setLine(l: SVGLineElement, x1: number, y1: number, x2: number, y2: number): void {
  l.setAttribute('x1', String(x1));
  l.setAttribute('y1', String(y1));
  l.setAttribute('x2', String(x2));
  l.setAttribute('y2', String(y2));
}

/** An axis label with an arrow toward increasing values; an axis without effects gets none. */
function axisText(axis: ActionDef['x'], n: number): string {
  const label = clip(axis.label, n);
  return axis.effects.length ? `${label} →` : label;
}

function clip(s: string, n: number): string {
  return s.length > n ? s.slice(0, n - 1) + '…' : s;
}
