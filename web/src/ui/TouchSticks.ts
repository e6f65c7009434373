// On-screen controls for touch screens: two virtual sticks (left: lean x / crouch y, right:
// twist x / bend y) and the three buttons, over a positioned host (the 3D viewport). The sticks'
// offsets go through the same table and dead zone as a pad's axes (sticksToControls), so screen
// right is toes and screen down is crouch, as on a pad. Each stick follows one pointer (pointer
// capture), so both thumbs work at once.
//
// Styles are set through element.style, not a <style> element or style attributes: the built
// site's CSP (csp.ts, style-src 'self') blocks those, and CSSOM writes are allowed.
import type { TouchSink } from '../input/InputDevices';
import {
  RIDE_BUTTONS, RIDE_KEYS, sticksToControls, zeroControls, type DeadZone, type RideAction,
} from '../input/rideControls';

const BASE = 128; // stick diameter, CSS px
const KNOB = 56;
const TRAVEL = 44; // knob offset at full deflection, px
const EDGE = 16; // inset from the host's edges, px
/** A thumb rests less still than a spring-centred stick; the rim is reached a bit before the end. */
export const TOUCH_DEAD_ZONE: Readonly<DeadZone> = { inner: 0.12, outer: 0.95 };

type Style = Partial<Record<keyof CSSStyleDeclaration, string>>;
const css = (el: HTMLElement, s: Style) => Object.assign(el.style, s);

interface Stick {
  base: HTMLElement;
  knob: HTMLElement;
  pointerId: number | null;
  cx: number;
  cy: number;
  x: number;
  y: number;
}

const BUTTON_ORDER: readonly RideAction[] = ['back-grab', 'front-grab', 'crouch'];

export class TouchSticks {
  readonly root: HTMLElement;
  private readonly left: Stick;
  private readonly right: Stick;
  private readonly out = zeroControls();
  private readonly coarse: MediaQueryList | null;
  private forced: boolean | null;
  private visible = false;

  constructor(host: HTMLElement, private readonly sink: TouchSink, opts: { show?: boolean } = {}) {
    this.root = document.createElement('div');
    this.root.className = 'touch-sticks';
    this.root.setAttribute('role', 'group');
    this.root.setAttribute('aria-label', 'Touch controls');
    css(this.root, {
      position: 'absolute', inset: '0', zIndex: '2', pointerEvents: 'none',
      userSelect: 'none', webkitUserSelect: 'none',
    });
    this.root.addEventListener('contextmenu', (ev) => ev.preventDefault()); // long presses

    this.left = this.stick('left', 'Left stick: lean (left heels, right toes), crouch (up tall, down deep)', 'lean · crouch');
    this.right = this.stick('right', 'Right stick: twist (left, right), waist bend (up back, down forward)', 'twist · bend');

    const row = document.createElement('div');
    css(row, {
      position: 'absolute', right: `${EDGE}px`, bottom: `${EDGE + BASE + 12}px`,
      display: 'flex', gap: '8px', pointerEvents: 'none',
    });
    for (const action of BUTTON_ORDER) row.append(this.button(action));
    this.root.append(this.left.base, this.right.base, row);
    host.append(this.root);

    this.coarse = typeof matchMedia === 'function' ? matchMedia('(pointer: coarse)') : null;
    this.coarse?.addEventListener('change', this.apply);
    this.forced = opts.show ?? null;
    this.apply();
  }

  /** Shows (true) or hides (false) the controls whatever the pointer; null: only on coarse pointers. */
  show(on: boolean | null): void {
    this.forced = on;
    this.apply();
  }

  get shown(): boolean {
    return this.visible;
  }

  dispose(): void {
    this.coarse?.removeEventListener('change', this.apply);
    this.release(this.left);
    this.release(this.right);
    this.root.remove();
  }

  private apply = (): void => {
    this.visible = this.forced ?? this.coarse?.matches ?? false;
    this.root.hidden = !this.visible;
    if (!this.visible) {
      this.release(this.left);
      this.release(this.right);
    }
  };

  private stick(side: 'left' | 'right', label: string, caption: string): Stick {
    const base = document.createElement('div');
    base.className = `touch-stick touch-stick-${side}`;
    base.setAttribute('role', 'group');
    base.setAttribute('aria-roledescription', 'joystick');
    base.setAttribute('aria-label', label);
    css(base, {
      position: 'absolute', bottom: `${EDGE}px`, [side]: `${EDGE}px`,
      width: `${BASE}px`, height: `${BASE}px`, borderRadius: '50%',
      border: '1px solid var(--line-2, #2f3b50)', background: 'rgba(22, 28, 38, 0.55)',
      pointerEvents: 'auto', touchAction: 'none',
    } as Style);
    const text = document.createElement('span');
    text.textContent = caption;
    text.setAttribute('aria-hidden', 'true');
    css(text, {
      position: 'absolute', left: '0', right: '0', top: '8px', textAlign: 'center',
      font: '10px var(--font, sans-serif)', color: 'var(--muted, #7a8699)', pointerEvents: 'none',
    });
    const knob = document.createElement('div');
    knob.setAttribute('aria-hidden', 'true');
    css(knob, {
      position: 'absolute', left: `${(BASE - KNOB) / 2}px`, top: `${(BASE - KNOB) / 2}px`,
      width: `${KNOB}px`, height: `${KNOB}px`, borderRadius: '50%',
      background: 'var(--accent, #5ab0ff)', opacity: '0.55', pointerEvents: 'none',
    });
    base.append(text, knob);
    const s: Stick = { base, knob, pointerId: null, cx: 0, cy: 0, x: 0, y: 0 };

    base.addEventListener('pointerdown', (ev) => {
      if (s.pointerId !== null || (ev.pointerType === 'mouse' && ev.button !== 0)) return;
      ev.preventDefault();
      s.pointerId = ev.pointerId;
      base.setPointerCapture?.(ev.pointerId);
      const r = base.getBoundingClientRect();
      s.cx = r.left + r.width / 2;
      s.cy = r.top + r.height / 2;
      knob.style.opacity = '0.85';
      this.move(s, ev.clientX, ev.clientY);
    });
    base.addEventListener('pointermove', (ev) => {
      if (ev.pointerId === s.pointerId) this.move(s, ev.clientX, ev.clientY);
    });
    const end = (ev: PointerEvent) => {
      if (ev.pointerId === s.pointerId) this.release(s);
    };
    base.addEventListener('pointerup', end);
    base.addEventListener('pointercancel', end);
    base.addEventListener('lostpointercapture', end);
    return s;
  }

  private move(s: Stick, clientX: number, clientY: number): void {
    let x = (clientX - s.cx) / TRAVEL;
    let y = (clientY - s.cy) / TRAVEL;
    const m = Math.hypot(x, y);
    if (m > 1) {
      x /= m;
      y /= m;
    }
    s.x = x;
    s.y = y;
    s.knob.style.transform = `translate(${(x * TRAVEL).toFixed(1)}px, ${(y * TRAVEL).toFixed(1)}px)`;
    this.emit();
  }

  private release(s: Stick): void {
    const had = s.pointerId !== null || s.x !== 0 || s.y !== 0;
    s.pointerId = null;
    s.x = 0;
    s.y = 0;
    s.knob.style.transform = '';
    s.knob.style.opacity = '0.55';
    if (had) this.emit();
  }

  // Screen axes run like a pad's (x right +, y down +), so the pad's table applies unchanged.
  private emit(): void {
    sticksToControls(this.left.x, this.left.y, this.right.x, this.right.y, this.out, TOUCH_DEAD_ZONE);
    this.sink.setTouch(this.out);
  }

  private button(action: RideAction): HTMLButtonElement {
    const pad = RIDE_BUTTONS.find((b) => b.action === action);
    const keys = RIDE_KEYS.filter((k) => k.action === action).map((k) => k.label).join(' or ');
    const does = pad?.does ?? action;
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'touch-button';
    b.dataset.action = action;
    b.textContent = action === 'crouch' ? 'crouch' : does;
    b.setAttribute('aria-label', `${does}${action !== 'crouch' ? ' (press again quickly for a faster grab)' : ''}; key ${keys}`);
    css(b, {
      minWidth: '60px', minHeight: '52px', padding: '4px 8px', borderRadius: '12px',
      border: '1px solid var(--line-2, #2f3b50)', background: 'rgba(27, 34, 48, 0.8)',
      color: 'var(--text, #e5e9f0)', font: '600 12px var(--font, sans-serif)', lineHeight: '1.15',
      pointerEvents: 'auto', touchAction: 'none', cursor: 'pointer',
    });
    const lit = (on: boolean) => {
      b.style.background = on ? 'var(--accent-2, #2f86d6)' : 'rgba(27, 34, 48, 0.8)';
    };
    b.addEventListener('pointerdown', (ev) => {
      if (ev.pointerType === 'mouse' && ev.button !== 0) return;
      ev.preventDefault(); // no focus, no emulated mouse events
      lit(true);
      this.sink.pressTouch(action);
    });
    for (const type of ['pointerup', 'pointercancel', 'pointerleave'] as const) b.addEventListener(type, () => lit(false));
    // A keyboard activation (Enter, or Space on the focused button) is a click with detail 0;
    // pointer clicks were already pressed on pointerdown.
    b.addEventListener('click', (ev) => {
      if (ev.detail === 0) this.sink.pressTouch(action);
    });
    return b;
  }
}
