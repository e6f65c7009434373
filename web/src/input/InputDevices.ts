// The ride's input devices, the DOM side of rideControls.ts: gamepads (polled), the keyboard and the
// touch sticks, merged into one RideControls the page hands the simulation each frame.
//
//   - Gamepads: `navigator.getGamepads()` is re-read on every `poll` (Chrome hands out snapshots,
//     Firefox live objects; a Playwright stub that replaces getGamepads works the same). The
//     browser hides pads until a pad button is pressed, so the status asks for one. The pad used
//     last (stick beyond its dead zone, or a button held) is the one read.
//   - Keys: held keys by KeyboardEvent.code, ramped. Ignored while the focus is in a field
//     (input, textarea, select, contentEditable); Space is never taken from a focused button.
//   - Merge: the pad when it is off centre, else the keys, else the touch sticks.
// Presses from all three are timed by `poll`'s clock, so repeats chain across a frame's events.
import {
  copyControls, describePad, hasInput, isStandard, KeyRamp, PressTracker, readGamepad, readKeyboard,
  RIDE_BUTTONS, rideKey, setControls, zeroControls,
  type GamepadLike, type PadReadout, type RideAction, type RideControls, type RidePress,
} from './rideControls';

export type InputSource = 'gamepad' | 'keyboard' | 'touch' | 'none';

export const NO_PAD_STATUS = 'no pad: press a button on your gamepad';

/** What the touch sticks need of the devices. */
export interface TouchSink {
  setTouch(controls: Readonly<RideControls>): void;
  pressTouch(action: RideAction): void;
}

export interface InputDevicesOptions {
  /** Where key events are heard (default: the window). */
  keyTarget?: EventTarget;
  /** The window for gamepad events, blur and the navigator (default: the global one). */
  win?: Window;
  /** Key ramp, units per second. */
  rampRate?: number;
}

interface PadState {
  index: number;
  id: string;
  pad: GamepadLike | null;
  /** Seen in this poll's getGamepads(). */
  seen: boolean;
  /** poll time of the last stick or button use; -Infinity before any. */
  usedMs: number;
  /** Order of appearance: the newest pad wins among unused ones. */
  seq: number;
  /** PressTracker button names, one per RIDE_BUTTONS row (built once, not per frame). */
  keys: string[];
}

// Longest frame a key ramp step takes: after a stalled tab, keys do not jump a full second.
const MAX_DT = 0.1;
// getGamepads() stubs sometimes return a plain object ({0: pad}) without a length.
const MAX_PADS = 8;

export class InputDevices implements TouchSink {
  /** The merged controls: one object, rewritten by every `poll`. */
  readonly controls: RideControls = zeroControls();
  readonly padControls: RideControls = zeroControls();
  readonly keyControls: RideControls;
  readonly touchControls: RideControls = zeroControls();
  source: InputSource = 'none';
  padStatus = NO_PAD_STATUS;
  /** The pad read this frame, or null. */
  pad: GamepadLike | null = null;
  /** The calibration readout of `pad` (one object, reused), or null. */
  readout: PadReadout | null = null;

  private readonly win: Window;
  private readonly keyTarget: EventTarget;
  private readonly keys = new Set<string>();
  private readonly keyTargets = zeroControls();
  private readonly ramp: KeyRamp;
  private readonly tracker = new PressTracker();
  private readonly pads: (PadState | undefined)[] = [];
  private readonly padScratch = zeroControls();
  private readonly readoutObj: PadReadout = {
    id: '', index: 0, mapping: '', standard: false, note: '', axes: [], pressed: [], controls: zeroControls(),
  };
  private seq = 0;
  private lost: string | null = null;
  private apiNote: string | null = null;
  private lastPollMs: number | null = null;
  // Presses land here between drains; two arrays swapped, so draining allocates nothing.
  private pending: RidePress[] = [];
  private drained: RidePress[] = [];
  // Key and touch downs wait for the next poll to be timed on its clock.
  private queued: RideAction[] = [];
  private disposed = false;

  constructor(opts: InputDevicesOptions = {}) {
    this.win = opts.win ?? window;
    this.keyTarget = opts.keyTarget ?? this.win;
    this.ramp = new KeyRamp(opts.rampRate);
    this.keyControls = this.ramp.value;
    this.keyTarget.addEventListener('keydown', this.onKeyDown as EventListener);
    this.keyTarget.addEventListener('keyup', this.onKeyUp as EventListener);
    this.win.addEventListener('blur', this.onBlur);
    this.win.addEventListener('gamepadconnected', this.onPadConnected);
    this.win.addEventListener('gamepaddisconnected', this.onPadDisconnected);
    if (typeof this.win.navigator?.getGamepads !== 'function') this.apiNote = 'no Gamepad API in this browser: keys or touch';
    if (this.apiNote) this.padStatus = this.apiNote;
  }

  /** Reads every device once; call once per animation frame with its time (ms). */
  poll(nowMs: number): void {
    if (this.disposed) return;
    const dt = this.lastPollMs === null ? 0 : Math.min(MAX_DT, Math.max(0, (nowMs - this.lastPollMs) / 1000));
    this.lastPollMs = nowMs;

    const active = this.pollPads(nowMs);
    this.pad = active?.pad ?? null;
    if (this.pad) {
      readGamepad(this.pad, this.padControls);
      this.readout = describePad(this.pad, this.readoutObj);
    } else {
      setControls(this.padControls, 0, 0, 0, 0);
      this.readout = null;
    }
    this.padStatus = this.statusText();

    for (const action of this.queued) this.pending.push(this.tracker.press(action, nowMs));
    this.queued.length = 0;

    this.ramp.update(readKeyboard(this.keys, this.keyTargets), dt);

    if (hasInput(this.padControls)) this.use('gamepad', this.padControls);
    else if (hasInput(this.keyControls)) this.use('keyboard', this.keyControls);
    else if (hasInput(this.touchControls)) this.use('touch', this.touchControls);
    else this.use('none', null);
  }

  /** The presses since the last drain, oldest first. The array is reused: read it before the next drain. */
  drainPresses(): RidePress[] {
    const out = this.pending;
    this.pending = this.drained;
    this.pending.length = 0;
    this.drained = out;
    return out;
  }

  /** The touch sticks' controls (copied). */
  setTouch(controls: Readonly<RideControls>): void {
    copyControls(controls, this.touchControls);
  }

  /** A touch button's press; timed by the next poll. */
  pressTouch(action: RideAction): void {
    this.queued.push(action);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.keyTarget.removeEventListener('keydown', this.onKeyDown as EventListener);
    this.keyTarget.removeEventListener('keyup', this.onKeyUp as EventListener);
    this.win.removeEventListener('blur', this.onBlur);
    this.win.removeEventListener('gamepadconnected', this.onPadConnected);
    this.win.removeEventListener('gamepaddisconnected', this.onPadDisconnected);
    this.keys.clear();
    this.ramp.reset();
    this.tracker.reset();
    this.queued.length = 0;
    this.pending.length = 0;
    setControls(this.padControls, 0, 0, 0, 0);
    setControls(this.touchControls, 0, 0, 0, 0);
    this.use('none', null);
    this.pad = null;
    this.readout = null;
  }

  // ---------------------------------------------------------------------------- pads

  /** Reads getGamepads(), updates each pad's state and its presses; the pad to read, or null. */
  private pollPads(nowMs: number): PadState | null {
    for (const s of this.pads) if (s) s.seen = false;
    const list = this.gamepads();
    if (list) {
      const n = typeof list.length === 'number' ? list.length : MAX_PADS;
      for (let i = 0; i < n; i++) {
        const p = list[i];
        if (!p || !p.connected) continue;
        const s = this.padState(i, p);
        s.seen = true;
        s.pad = p;
        let used = hasInput(readGamepad(p, this.padScratch));
        for (let b = 0; b < p.buttons.length && !used; b++) used = !!p.buttons[b]?.pressed;
        if (used) s.usedMs = nowMs;
        for (let k = 0; k < RIDE_BUTTONS.length; k++) {
          const rb = RIDE_BUTTONS[k];
          const press = this.tracker.sample(s.keys[k], rb.action, !!p.buttons[rb.index]?.pressed, nowMs);
          if (press) this.pending.push(press);
        }
      }
    }
    let best: PadState | null = null;
    for (const s of this.pads) {
      if (!s) continue;
      if (!s.seen) {
        if (s.pad) this.gone(s);
        continue;
      }
      if (!best || s.usedMs > best.usedMs || (s.usedMs === best.usedMs && s.seq > best.seq)) best = s;
    }
    if (best) this.lost = null;
    return best;
  }

  private gamepads(): ArrayLike<GamepadLike | null> | null {
    const nav = this.win.navigator;
    if (typeof nav?.getGamepads !== 'function') return null;
    try {
      const list = nav.getGamepads() as unknown as ArrayLike<GamepadLike | null> | null;
      if (this.apiNote?.startsWith('gamepads blocked')) this.apiNote = null;
      return list;
    } catch {
      // A SecurityError: an embedding page's Permissions Policy forbids "gamepad".
      this.apiNote = 'gamepads blocked by this page\'s permissions policy: keys or touch';
      return null;
    }
  }

  private padState(index: number, p: GamepadLike): PadState {
    let s = this.pads[index];
    if (!s || s.id !== p.id) {
      if (s?.pad) this.gone(s);
      s = {
        index, id: p.id, pad: null, seen: false, usedMs: -Infinity, seq: ++this.seq,
        keys: RIDE_BUTTONS.map((b) => `pad${index}:${b.index}`),
      };
      this.pads[index] = s;
    }
    return s;
  }

  /** A pad vanished (unplugged, or the event came first): its buttons up, its sticks no longer read. */
  private gone(s: PadState): void {
    if (this.pad && s.pad === this.pad) this.lost = s.id;
    this.tracker.releaseAll(`pad${s.index}:`);
    s.pad = null;
    s.usedMs = -Infinity;
  }

  private statusText(): string {
    if (this.pad) return isStandard(this.pad) ? this.pad.id : `${this.pad.id} (non-standard mapping)`;
    if (this.apiNote) return this.apiNote;
    if (this.lost !== null) return `pad disconnected: ${this.lost}; reconnect it and press a button`;
    return NO_PAD_STATUS;
  }

  private onPadConnected = (ev: Event): void => {
    const p = (ev as Partial<GamepadEvent>).gamepad as GamepadLike | undefined;
    if (!p) return;
    // The newest pad is read until another is used.
    const s = this.padState(p.index ?? 0, p);
    s.seq = ++this.seq;
  };

  private onPadDisconnected = (ev: Event): void => {
    const p = (ev as Partial<GamepadEvent>).gamepad as GamepadLike | undefined;
    const s = p ? this.pads[p.index ?? 0] : undefined;
    if (!s || (p && s.id !== p.id)) return;
    // Now, not at the next poll: the controls go to 0 at once, and the status says why.
    const wasActive = this.pad !== null && s.pad === this.pad;
    this.gone(s);
    this.pads[s.index] = undefined;
    if (wasActive) {
      this.pad = null;
      this.readout = null;
      setControls(this.padControls, 0, 0, 0, 0);
      if (this.source === 'gamepad') this.use('none', null);
      this.padStatus = this.statusText();
    }
  };

  // ---------------------------------------------------------------------------- keys

  private onKeyDown = (ev: KeyboardEvent): void => {
    const key = rideKey(ev.code);
    if (!key || ev.ctrlKey || ev.metaKey || ev.altKey) return;
    if (keepsKeys(ev.target, ev.code)) return;
    ev.preventDefault(); // arrows and Space would scroll the page
    if (key.action) {
      if (!ev.repeat && !this.keys.has(ev.code)) this.queued.push(key.action);
    }
    this.keys.add(ev.code);
  };

  // Always: a key let go after the focus moved into a field must not stay held.
  private onKeyUp = (ev: KeyboardEvent): void => {
    this.keys.delete(ev.code);
  };

  // Keyups are lost while the window is away: forget every held key.
  private onBlur = (): void => {
    this.keys.clear();
  };

  private use(source: InputSource, from: RideControls | null): void {
    this.source = source;
    if (from) copyControls(from, this.controls);
    else setControls(this.controls, 0, 0, 0, 0);
  }
}

/**
 * The focused element keeps this key: fields keep all keys (typing, a range's arrows, a select's
 * arrows); a button, a link or a summary keeps Space (activating it).
 */
export function keepsKeys(target: EventTarget | null, code: string): boolean {
  const el = target as (Partial<HTMLElement> & { tagName?: string }) | null;
  if (!el?.tagName) return false;
  const tag = el.tagName.toUpperCase();
  if (tag === 'INPUT' || tag === 'TEXTAREA' || tag === 'SELECT' || el.isContentEditable) return true;
  if (code !== 'Space') return false;
  return tag === 'BUTTON' || tag === 'A' || tag === 'SUMMARY' || el.getAttribute?.('role') === 'button';
}
