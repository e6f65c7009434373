// The ride's controls panel: the mapping (pad, keys, touch), written from the same tables that
// read the input (RIDE_STICKS, RIDE_BUTTONS, RIDE_KEYS) so the two cannot disagree, and a live
// calibration readout. The DOM is built once; `update` (every frame) only rewrites text nodes whose
// text changed, and formats a number only when it changed.
import type { InputSource } from '../input/InputDevices';
import {
  PRESS_REPEAT_MS, RIDE_BUTTONS, RIDE_CHANNELS, RIDE_KEYS, RIDE_STICKS,
  type PadReadout, type RideChannel, type RideControls,
} from '../input/rideControls';

/** What the readout reads of InputDevices. */
export interface ControlsView {
  readonly controls: Readonly<RideControls>;
  readonly source: InputSource;
  readonly padStatus: string;
  readonly readout: PadReadout | null;
}

const SOURCE_TEXT: Record<InputSource, string> = {
  gamepad: 'gamepad', keyboard: 'keyboard', touch: 'touch sticks', none: 'none (centred)',
};

/** A text node that is written only when its text changes. */
class Field {
  readonly node = document.createTextNode('');
  set(text: string): void {
    if (this.node.data !== text) this.node.data = text;
  }
}

const signed = (v: number) => (v < 0 ? '' : '+') + v.toFixed(2);

function el<K extends keyof HTMLElementTagNameMap>(tag: K, cls?: string, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

function kbd(text: string): HTMLElement {
  return el('kbd', undefined, text);
}

function table(caption: string, rows: [Node[] | string, string][]): HTMLTableElement {
  const t = el('table', 'controls-table');
  Object.assign(t.style, { width: '100%', borderCollapse: 'collapse', margin: '0 0 10px', fontSize: '12px' });
  const c = el('caption', undefined, caption);
  Object.assign(c.style, { textAlign: 'left', color: 'var(--text-2)', fontWeight: '600', padding: '0 0 4px' });
  t.append(c);
  const body = el('tbody');
  for (const [what, does] of rows) {
    const tr = el('tr');
    const th = el('th');
    th.scope = 'row';
    Object.assign(th.style, { textAlign: 'left', fontWeight: '400', whiteSpace: 'nowrap', padding: '2px 10px 2px 0', verticalAlign: 'top' });
    if (typeof what === 'string') th.textContent = what;
    else th.append(...what);
    const td = el('td', undefined, does);
    Object.assign(td.style, { color: 'var(--text-2)', padding: '2px 0' });
    tr.append(th, td);
    body.append(tr);
  }
  t.append(body);
  return t;
}

/** "A / D" style key runs: <kbd>s joined by " / ". */
function keyRun(labels: string[]): Node[] {
  const out: Node[] = [];
  labels.forEach((l, i) => {
    if (i) out.push(document.createTextNode(' / '));
    out.push(kbd(l));
  });
  return out;
}

const CHANNEL_NAME: Record<RideChannel, string> = { lean: 'lean', crouch: 'crouch', bend: 'waist bend', twist: 'waist twist' };

export class ControlsHelp {
  readonly root: HTMLElement;
  private readonly source = new Field();
  private readonly status = new Field();
  private readonly note = new Field();
  private readonly axes = new Field();
  private readonly pressed = new Field();
  private readonly values: Record<RideChannel, Field> = { lean: new Field(), crouch: new Field(), bend: new Field(), twist: new Field() };
  // The numbers last written, so an unchanged frame formats nothing.
  private readonly lastValues: Record<RideChannel, number> = { lean: NaN, crouch: NaN, bend: NaN, twist: NaN };
  private readonly lastAxes: number[] = [];
  private lastPressed = '';
  private hadReadout: boolean | null = null;

  constructor(host: HTMLElement) {
    this.root = el('section', 'panel-section controls-help');
    this.root.setAttribute('aria-label', 'Ride controls');
    const head = el('div', 'section-head');
    head.append(el('h2', undefined, 'Ride controls'), el('span', 'section-help', 'gamepad · keys · touch'));
    this.root.append(head);

    const padRows: [Node[] | string, string][] = [];
    for (const s of RIDE_STICKS) {
      padRows.push([`${s.stick} stick ←→`, `${CHANNEL_NAME[s.x.channel]}: ${s.x.plus}, ${s.x.minus}`]);
      padRows.push([`${s.stick} stick ↑↓`, `${CHANNEL_NAME[s.y.channel]}: ${s.y.plus}, ${s.y.minus}`]);
    }
    for (const b of RIDE_BUTTONS) padRows.push([`${b.label} (${b.position})`, b.does]);
    this.root.append(table('Gamepad (standard mapping)', padRows));

    const keyRows: [Node[] | string, string][] = [];
    for (const ch of RIDE_CHANNELS) {
      const ks = RIDE_KEYS.filter((k) => k.channel === ch);
      if (ks.length) keyRows.push([keyRun(ks.map((k) => k.label)), ks.map((k) => k.does).join(' / ')]);
    }
    for (const b of RIDE_BUTTONS) {
      const ks = RIDE_KEYS.filter((k) => k.action === b.action);
      if (ks.length) keyRows.push([keyRun(ks.map((k) => k.label)), b.does]);
    }
    this.root.append(table('Keys', keyRows));

    const notes = el('p', 'muted');
    Object.assign(notes.style, { margin: '0 0 10px', fontSize: '11px' });
    notes.textContent =
      `Grabs: press again within ${PRESS_REPEAT_MS / 1000} s for a faster grab. ` +
      'Touch screens: the left stick leans and crouches, the right stick twists and bends, the three buttons grab and crouch. ' +
      'A gamepad shows up only after one of its buttons is pressed. Space does not crouch while a button has the focus.';
    this.root.append(notes);

    // Calibration readout: label / live value pairs.
    const grid = el('div', 'controls-readout mono');
    grid.setAttribute('aria-live', 'off');
    Object.assign(grid.style, { display: 'grid', gridTemplateColumns: 'auto 1fr', gap: '2px 10px', fontSize: '11px' });
    const row = (label: string, field: Field) => {
      const k = el('span', 'muted', label);
      const v = el('span');
      Object.assign(v.style, { overflowWrap: 'anywhere' });
      v.append(field.node);
      grid.append(k, v);
    };
    row('source', this.source);
    row('pad', this.status);
    row('mapping', this.note);
    row('raw axes', this.axes);
    row('buttons', this.pressed);
    for (const ch of RIDE_CHANNELS) row(CHANNEL_NAME[ch], this.values[ch]);
    this.root.append(grid);
    host.append(this.root);
  }

  update(devices: ControlsView): void {
    this.source.set(SOURCE_TEXT[devices.source]);
    this.status.set(devices.padStatus);
    const r = devices.readout;
    if (r) {
      this.note.set(r.standard ? 'standard' : `${r.mapping || 'none'}: ${r.note}`);
      if (this.hadReadout !== true || !sameNumbers(r.axes, this.lastAxes)) {
        this.lastAxes.length = 0;
        this.lastAxes.push(...r.axes);
        this.axes.set(r.axes.map((v, i) => `${i}:${signed(v)}`).join(' '));
      }
      const pressed = r.pressed.length ? r.pressed.join(' ') : '–';
      if (pressed !== this.lastPressed) this.pressed.set((this.lastPressed = pressed));
    } else if (this.hadReadout !== false) {
      this.note.set('–');
      this.axes.set('–');
      this.pressed.set('–');
      this.lastPressed = '';
      this.lastAxes.length = 0;
    }
    this.hadReadout = r !== null;
    for (const ch of RIDE_CHANNELS) {
      const v = devices.controls[ch];
      if (v !== this.lastValues[ch]) {
        this.lastValues[ch] = v;
        this.values[ch].set(signed(v));
      }
    }
  }
}

function sameNumbers(a: readonly number[], b: readonly number[]): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
