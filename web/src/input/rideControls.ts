// The gamepad ride's input (Zhao & van de Panne 2005, section 4.1, Figure 8), DOM-free:
// the sticks set four continuous channels every frame, three buttons fire palette actions.
// tests/rideInput.test.ts drives everything here with plain objects; InputDevices.ts is the DOM side.
//
// Sign conventions (W3C standard mapping: axes in [-1, 1], negative = left / up):
//   lean   = + left stick x    stick right = + = toward the toes (a regular rider seen from behind
//                              faces right), left = heels
//   crouch = + left stick y    stick down (pulled back) = + = crouched deep, up = standing tall
//   bend   = + right stick y   stick down = + = bent forward at the waist (waist.flex +), up = back
//   twist  = - right stick x   stick LEFT = + = the torso turns to the rider's left (waist.twist +,
//                              a positive turn about the model's up axis), right = -
// The keys and the touch sticks go through the same tables, so all three agree.

/** Continuous controls, each in [-1, 1] (the palette `public/models/palettes/ride.json` channels in this order). */
export interface RideControls {
  /** Left stick x: + toward the toes (the balance target), - toward the heels. */
  lean: number;
  /** Left stick y: + crouched deep (stick pulled down/back), - standing tall (stick pushed up). */
  crouch: number;
  /** Right stick y: + bent forward at the waist (stick down), - back. */
  bend: number;
  /** Right stick x: + twisting left (stick left), - right. */
  twist: number;
}

export type RideChannel = keyof RideControls;
export type RideAction = 'back-grab' | 'front-grab' | 'crouch';

/** A button press: the palette action id and the press's y in [0, 1] (how fast the pose comes). */
export interface RidePress {
  action: RideAction;
  y: number;
}

/** The channels in the palette's order. */
export const RIDE_CHANNELS: readonly RideChannel[] = ['lean', 'crouch', 'bend', 'twist'];

export function zeroControls(): RideControls {
  return { lean: 0, crouch: 0, bend: 0, twist: 0 };
}

export function setControls(out: RideControls, lean: number, crouch: number, bend: number, twist: number): RideControls {
  out.lean = lean;
  out.crouch = crouch;
  out.bend = bend;
  out.twist = twist;
  return out;
}

export function copyControls(from: Readonly<RideControls>, out: RideControls): RideControls {
  return setControls(out, from.lean, from.crouch, from.bend, from.twist);
}

/** Any channel off centre (the dead zones already made rest exactly 0). */
export function hasInput(c: Readonly<RideControls>): boolean {
  return c.lean !== 0 || c.crouch !== 0 || c.bend !== 0 || c.twist !== 0;
}

// ------------------------------------------------------------------------------ dead zone

/** A dead zone's radii, in stick units (1 = the rim). */
export interface DeadZone {
  inner: number;
  outer: number;
}

/** Below XInput's 0.24: worn pads drift more than new ones, but 0.15 keeps small leans reachable. */
export const RIDE_DEAD_ZONE: Readonly<DeadZone> = { inner: 0.15, outer: 0.95 };

const clamp1 = (v: number) => (v > 1 ? 1 : v < -1 ? -1 : v);
const finite = (v: number | undefined) => (typeof v === 'number' && Number.isFinite(v) ? v : 0);

/**
 * A radial dead zone on a stick's (x, y): magnitudes up to `inner` read 0, from `inner` to `outer`
 * rescale linearly to 0..1 (so the output grows from 0 with no step), beyond `outer` read 1.
 * The direction is kept: radial, not per axis, so a diagonal is not snapped to an axis and its
 * magnitude maps like any other direction's. Writes into `out` when given (no allocation).
 */
export function radialDeadZone(
  x: number, y: number, inner = RIDE_DEAD_ZONE.inner, outer = RIDE_DEAD_ZONE.outer,
  out: { x: number; y: number } = { x: 0, y: 0 },
): { x: number; y: number } {
  x = finite(x);
  y = finite(y);
  const m = Math.hypot(x, y);
  if (m <= inner || m === 0) {
    out.x = 0;
    out.y = 0;
    return out;
  }
  const span = outer - inner;
  const scaled = span > 0 ? Math.min(1, (m - inner) / span) : 1;
  out.x = clamp1((x / m) * scaled);
  out.y = clamp1((y / m) * scaled);
  return out;
}

// ------------------------------------------------------------------------------ the pad

export interface GamepadButtonLike {
  readonly pressed: boolean;
  readonly value: number;
}

/** The part of a `Gamepad` read here (a real Gamepad fits; so does a test's or Playwright's stub). */
export interface GamepadLike {
  readonly id: string;
  readonly index?: number;
  readonly mapping: string;
  readonly axes: readonly number[];
  readonly buttons: readonly GamepadButtonLike[];
  readonly connected: boolean;
  readonly timestamp: number;
}

export interface StickAxis {
  channel: RideChannel;
  /** +1: the channel follows the axis; -1: it is the axis reversed. */
  sign: 1 | -1;
  /** What + of the channel is, in words (legend). */
  plus: string;
  minus: string;
}

export interface RideStick {
  stick: 'left' | 'right';
  /** Standard-mapping axis indices. */
  xAxis: number;
  yAxis: number;
  x: StickAxis;
  y: StickAxis;
}

/** The sticks (standard mapping): both the reading and the legend use this table. */
export const RIDE_STICKS: readonly RideStick[] = [
  {
    stick: 'left', xAxis: 0, yAxis: 1,
    x: { channel: 'lean', sign: 1, plus: 'right = toes', minus: 'left = heels' },
    y: { channel: 'crouch', sign: 1, plus: 'down = crouch deep', minus: 'up = stand tall' },
  },
  {
    stick: 'right', xAxis: 2, yAxis: 3,
    x: { channel: 'twist', sign: -1, plus: 'left = twist left', minus: 'right = twist right' },
    y: { channel: 'bend', sign: 1, plus: 'down = bend forward', minus: 'up = bend back' },
  },
];

export interface RideButton {
  /** Standard-mapping button index. */
  index: number;
  action: RideAction;
  /** Xbox / PlayStation face labels. */
  label: string;
  /** Where it is on a standard pad. */
  position: string;
  does: string;
}

/** The buttons (standard mapping), as the page shows them. */
export const RIDE_BUTTONS: readonly RideButton[] = [
  { index: 0, action: 'crouch', label: 'A / ✕', position: 'bottom face button', does: 'crouch: back to riding' },
  { index: 2, action: 'back-grab', label: 'X / □', position: 'left face button', does: 'back grab' },
  { index: 1, action: 'front-grab', label: 'B / ○', position: 'right face button', does: 'front grab' },
];

const scratch = { x: 0, y: 0 };

/**
 * Four raw stick axes (standard order: left x, left y, right x, right y) to controls through
 * RIDE_STICKS, each stick through its own radial dead zone. Used by the pad and the touch sticks.
 */
export function sticksToControls(
  lx: number, ly: number, rx: number, ry: number,
  out: RideControls = zeroControls(), zone: Readonly<DeadZone> = RIDE_DEAD_ZONE,
): RideControls {
  for (const s of RIDE_STICKS) {
    const left = s.stick === 'left';
    radialDeadZone(left ? lx : rx, left ? ly : ry, zone.inner, zone.outer, scratch);
    out[s.x.channel] = s.x.sign * scratch.x + 0; // + 0: no -0 in readouts
    out[s.y.channel] = s.y.sign * scratch.y + 0;
  }
  return out;
}

/** Whether a pad's axes and buttons mean what the standard mapping says. */
export function isStandard(pad: Pick<GamepadLike, 'mapping'>): boolean {
  return pad.mapping === 'standard';
}

/**
 * A pad's controls: axes 0-3 as the standard mapping's sticks. A pad with another mapping is read
 * the same way (most put the sticks there anyway) but flagged by `isStandard` / `describePad`.
 */
export function readGamepad(pad: GamepadLike, out: RideControls = zeroControls(), zone: Readonly<DeadZone> = RIDE_DEAD_ZONE): RideControls {
  const a = pad.axes;
  return sticksToControls(a[0], a[1], a[2], a[3], out, zone);
}

/** The action a standard button index fires, or null. */
export function buttonAction(index: number): RideAction | null {
  for (const b of RIDE_BUTTONS) if (b.index === index) return b.action;
  return null;
}

export interface PadReadout {
  id: string;
  index: number;
  mapping: string;
  standard: boolean;
  /** Set when the mapping is not standard: what that means here. */
  note: string;
  /** All raw axes, rounded to 2 decimals. */
  axes: number[];
  /** Indices of the buttons held. */
  pressed: number[];
  /** The processed controls (dead zones applied). */
  controls: RideControls;
}

export const NON_STANDARD_NOTE = 'not a standard mapping: axes 0-3 are read as the sticks, the buttons may differ';

const round2 = (v: number) => Math.round(finite(v) * 100) / 100 + 0;

/** A readout of a pad for the calibration panel; reuses `out` (its arrays too) when given. */
export function describePad(pad: GamepadLike, out?: PadReadout): PadReadout {
  const r: PadReadout = out ?? { id: '', index: 0, mapping: '', standard: false, note: '', axes: [], pressed: [], controls: zeroControls() };
  r.id = pad.id;
  r.index = pad.index ?? 0;
  r.mapping = pad.mapping;
  r.standard = isStandard(pad);
  r.note = r.standard ? '' : NON_STANDARD_NOTE;
  r.axes.length = pad.axes.length;
  for (let i = 0; i < pad.axes.length; i++) r.axes[i] = round2(pad.axes[i]);
  r.pressed.length = 0;
  for (let i = 0; i < pad.buttons.length; i++) if (pad.buttons[i]?.pressed) r.pressed.push(i);
  readGamepad(pad, r.controls);
  return r;
}

// ------------------------------------------------------------------------------ presses

/** The paper: "multiple-presses result in faster grab actions". */
export const PRESS_FIRST_Y = 0.3;
export const PRESS_STEP_Y = 0.35;
export const PRESS_REPEAT_MS = 500;

/**
 * Button edges to presses. A button held down is one press (its down transition). A press of an
 * action within PRESS_REPEAT_MS of that action's previous press is a repeat: each repeat adds
 * PRESS_STEP_Y to the first press's y, up to 1; a slower press starts again at PRESS_FIRST_Y.
 */
export class PressTracker {
  private held = new Map<string, boolean>();
  private lastMs = new Map<RideAction, number>();
  private lastRepeats = new Map<RideAction, number>();

  /**
   * One physical button's state this frame (`button` names it: 'pad0:2', 'KeyJ'); the press on its
   * down transition, else null. A button seen for the first time held counts as pressed now.
   */
  sample(button: string, action: RideAction, down: boolean, nowMs: number): RidePress | null {
    const was = this.held.get(button) ?? false;
    if (was !== down) this.held.set(button, down);
    return down && !was ? this.press(action, nowMs) : null;
  }

  /** A down event already edge-detected (a key's first keydown, a touch). */
  press(action: RideAction, nowMs: number): RidePress {
    const last = this.lastMs.get(action);
    const dt = last === undefined ? Infinity : nowMs - last;
    const repeats = dt >= 0 && dt <= PRESS_REPEAT_MS ? (this.lastRepeats.get(action) ?? 0) + 1 : 0;
    this.lastMs.set(action, nowMs);
    this.lastRepeats.set(action, repeats);
    // Rounded: 0.3 + 0.35 + 0.35 would be 0.9999999999999999.
    const y = Math.min(1, Math.round((PRESS_FIRST_Y + PRESS_STEP_Y * repeats) * 1e6) / 1e6);
    return { action, y };
  }

  /** Forgets held buttons (a pad gone, the window blurred): their next down is a press. */
  releaseAll(prefix = ''): void {
    for (const key of this.held.keys()) if (key.startsWith(prefix)) this.held.set(key, false);
  }

  reset(): void {
    this.held.clear();
    this.lastMs.clear();
    this.lastRepeats.clear();
  }
}

// ------------------------------------------------------------------------------ keyboard

export interface RideKey {
  /** KeyboardEvent.code (the key's place, whatever the layout: WASD stays WASD on AZERTY). */
  code: string;
  /** The legend's text. */
  label: string;
  /** A stick key: the channel it pushes and which way. */
  channel?: RideChannel;
  value?: 1 | -1;
  /** A button key: the action it fires. */
  action?: RideAction;
  does: string;
}

/** The keys: reading and legend both use this table. */
export const RIDE_KEYS: readonly RideKey[] = [
  { code: 'KeyA', label: 'A', channel: 'lean', value: -1, does: 'lean to the heels' },
  { code: 'KeyD', label: 'D', channel: 'lean', value: 1, does: 'lean to the toes' },
  { code: 'KeyW', label: 'W', channel: 'crouch', value: -1, does: 'stand tall' },
  { code: 'KeyS', label: 'S', channel: 'crouch', value: 1, does: 'crouch deep' },
  { code: 'ArrowLeft', label: '←', channel: 'twist', value: 1, does: 'twist left' },
  { code: 'ArrowRight', label: '→', channel: 'twist', value: -1, does: 'twist right' },
  { code: 'ArrowUp', label: '↑', channel: 'bend', value: -1, does: 'bend back' },
  { code: 'ArrowDown', label: '↓', channel: 'bend', value: 1, does: 'bend forward' },
  { code: 'KeyJ', label: 'J', action: 'back-grab', does: 'back grab' },
  { code: 'KeyK', label: 'K', action: 'front-grab', does: 'front grab' },
  // Not Space: it stays the page's play / pause in every mode.
  { code: 'KeyL', label: 'L', action: 'crouch', does: 'crouch: back to riding' },
];

const KEY_BY_CODE = new Map(RIDE_KEYS.map((k) => [k.code, k]));

/** The table's row for a KeyboardEvent.code, or undefined (the key is not ours). */
export function rideKey(code: string): RideKey | undefined {
  return KEY_BY_CODE.get(code);
}

/**
 * The keys held to target controls: each key pushes its channel to ±1, opposite keys cancel. Not
 * normalised on diagonals: the channels are independent joints, not one stick's direction.
 */
export function readKeyboard(keys: ReadonlySet<string>, out: RideControls = zeroControls()): RideControls {
  setControls(out, 0, 0, 0, 0);
  for (const k of RIDE_KEYS) if (k.channel && k.value && keys.has(k.code)) out[k.channel] += k.value;
  for (const ch of RIDE_CHANNELS) out[ch] = clamp1(out[ch]);
  return out;
}

/** Keys are 0 or 1: without a ramp a tap would jerk the joint targets. Units per second. */
export const KEY_RAMP_RATE = 6;

/** Moves each channel toward its target at `rate` per second, never past it. */
export class KeyRamp {
  /** The ramped controls: the same object every call. */
  readonly value: RideControls = zeroControls();

  constructor(public rate = KEY_RAMP_RATE) {}

  update(target: Readonly<RideControls>, dt: number): RideControls {
    const step = Number.isFinite(dt) && dt > 0 ? this.rate * dt : 0;
    const v = this.value;
    for (const ch of RIDE_CHANNELS) {
      const d = target[ch] - v[ch];
      v[ch] = Math.abs(d) <= step ? target[ch] : v[ch] + (d > 0 ? step : -step);
    }
    return v;
  }

  reset(): void {
    setControls(this.value, 0, 0, 0, 0);
  }
}
