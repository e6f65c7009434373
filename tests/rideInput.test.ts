// The ride's input, pure parts (no DOM): the radial dead zone, the standard mapping from a stubbed
// pad, the press repeat-speed rule, the keyboard table and the key ramp.
import { describe, expect, it } from 'vitest';
import {
  buttonAction, describePad, hasInput, isStandard, KeyRamp, PressTracker, radialDeadZone, readGamepad,
  readKeyboard, RIDE_BUTTONS, RIDE_CHANNELS, RIDE_KEYS, RIDE_STICKS, rideKey, sticksToControls,
  type GamepadLike, type RideControls, type RidePress,
} from '../web/src/input/rideControls';
import { keepsKeys } from '../web/src/input/InputDevices';

/** A standard-mapping pad like the Playwright stub: 4 axes, 17 buttons. */
function pad(axes: number[] = [0, 0, 0, 0], pressed: number[] = [], mapping = 'standard'): GamepadLike {
  return {
    id: 'Stub pad (STANDARD GAMEPAD)', index: 0, mapping, connected: true, timestamp: 0, axes,
    buttons: Array.from({ length: 17 }, (_, i) => ({ pressed: pressed.includes(i), value: pressed.includes(i) ? 1 : 0 })),
  };
}

const mag = (p: { x: number; y: number }) => Math.hypot(p.x, p.y);

describe('radial dead zone', () => {
  it('reads 0 inside the inner radius, in every direction', () => {
    for (const [x, y] of [[0, 0], [0.1, 0], [0, -0.15], [0.1, 0.1], [-0.106, 0.106]]) {
      const p = radialDeadZone(x, y);
      expect(p.x).toBe(0);
      expect(p.y).toBe(0);
    }
  });

  it('is radial: (0.12, 0.12) is past 0.15 although each axis is below it', () => {
    expect(mag(radialDeadZone(0.12, 0.12))).toBeGreaterThan(0);
  });

  it('grows continuously from 0 at the inner edge and linearly to 1 at the outer', () => {
    expect(mag(radialDeadZone(0.15 + 1e-9, 0))).toBeLessThan(1e-6);
    expect(radialDeadZone(0.151, 0).x).toBeCloseTo(0.001 / 0.8, 9);
    expect(radialDeadZone(0.55, 0).x).toBeCloseTo(0.5, 9);
    expect(radialDeadZone(0.95, 0).x).toBeCloseTo(1, 9);
    // No step anywhere: small input steps make small output steps.
    let prev = 0;
    for (let m = 0; m <= 1.2; m += 0.001) {
      const v = radialDeadZone(m, 0).x;
      expect(v - prev).toBeLessThanOrEqual(0.001 / 0.8 + 1e-9);
      expect(v).toBeGreaterThanOrEqual(prev);
      prev = v;
    }
  });

  it('keeps a diagonal\'s direction and maps its magnitude like an axis\'s', () => {
    for (const m of [0.3, 0.55, 0.8]) {
      const d = radialDeadZone(m * Math.SQRT1_2, -m * Math.SQRT1_2);
      expect(mag(d)).toBeCloseTo(radialDeadZone(m, 0).x, 9);
      expect(d.x).toBeCloseTo(-d.y, 12);
    }
    // A per-axis zone would snap (0.5, 0.1) onto the x axis; this one keeps the small y.
    const p = radialDeadZone(0.5, 0.1);
    expect(p.y / p.x).toBeCloseTo(0.2, 9);
  });

  it('clamps the outer ring (and a square gate\'s corners) to magnitude 1', () => {
    for (const [x, y] of [[1, 0], [0, -1], [0.96, 0], [1, 1], [-0.9, 0.9]]) expect(mag(radialDeadZone(x, y))).toBeCloseTo(1, 12);
    const c = radialDeadZone(1, 1);
    expect(c.x).toBeCloseTo(Math.SQRT1_2, 12);
  });

  it('takes other radii, reads NaN as centred and writes into a given object', () => {
    expect(radialDeadZone(0.2, 0, 0.24, 1).x).toBe(0);
    expect(radialDeadZone(0.62, 0, 0.24, 1).x).toBeCloseTo(0.5, 9);
    expect(radialDeadZone(NaN, 0.5).x).toBe(0);
    const out = { x: 9, y: 9 };
    expect(radialDeadZone(0, 0, 0.15, 0.95, out)).toBe(out);
    expect(out).toEqual({ x: 0, y: 0 });
  });
});

describe('standard mapping', () => {
  it('reads the sticks with the documented signs', () => {
    // Left stick right (+x) = toes; down (+y) = crouched deep.
    expect(readGamepad(pad([1, 0, 0, 0]))).toEqual({ lean: 1, crouch: 0, bend: 0, twist: 0 });
    expect(readGamepad(pad([-1, 0, 0, 0])).lean).toBe(-1);
    expect(readGamepad(pad([0, 1, 0, 0])).crouch).toBe(1);
    expect(readGamepad(pad([0, -1, 0, 0])).crouch).toBe(-1);
    // Right stick down (+y) = bent forward; LEFT (-x) = + twist (twisting left).
    expect(readGamepad(pad([0, 0, 0, 1])).bend).toBe(1);
    expect(readGamepad(pad([0, 0, 0, -1])).bend).toBe(-1);
    expect(readGamepad(pad([0, 0, -1, 0])).twist).toBe(1);
    expect(readGamepad(pad([0, 0, 1, 0])).twist).toBe(-1);
  });

  it('gives each stick its own dead zone, and rest reads exactly 0', () => {
    const c = readGamepad(pad([0.1, -0.08, 0.05, 0.12]));
    expect(c).toEqual({ lean: 0, crouch: 0, bend: 0, twist: 0 });
    expect(hasInput(c)).toBe(false);
    expect(Object.is(c.twist, -0)).toBe(false);
    const m = readGamepad(pad([0.55, 0, 0.05, 0]));
    expect(m.lean).toBeCloseTo(0.5, 9);
    expect(m.twist).toBe(0);
  });

  it('reads missing axes as 0, and writes into a given object', () => {
    const out: RideControls = { lean: 5, crouch: 5, bend: 5, twist: 5 };
    expect(readGamepad(pad([1, 0]), out)).toBe(out);
    expect(out).toEqual({ lean: 1, crouch: 0, bend: 0, twist: 0 });
  });

  it('maps the face buttons: A crouch, X back grab, B front grab', () => {
    expect(buttonAction(0)).toBe('crouch');
    expect(buttonAction(2)).toBe('back-grab');
    expect(buttonAction(1)).toBe('front-grab');
    expect(buttonAction(3)).toBeNull();
    expect(RIDE_BUTTONS.map((b) => b.action).sort()).toEqual(['back-grab', 'crouch', 'front-grab']);
  });

  it('reads a non-standard pad the same way but flags it', () => {
    const p = pad([1, 0, 0, 0], [], '');
    expect(isStandard(p)).toBe(false);
    expect(readGamepad(p).lean).toBe(1);
    const r = describePad(p);
    expect(r.standard).toBe(false);
    expect(r.note).toMatch(/not a standard mapping/);
    expect(describePad(pad()).note).toBe('');
  });

  it('describes a pad for the calibration readout, reusing its object', () => {
    const r = describePad(pad([0.123, -0.456, 1, 0.004, -0.004], [2, 16]));
    expect(r.id).toBe('Stub pad (STANDARD GAMEPAD)');
    expect(r.mapping).toBe('standard');
    expect(r.axes).toEqual([0.12, -0.46, 1, 0, 0]);
    expect(Object.is(r.axes[4], -0)).toBe(false);
    expect(r.pressed).toEqual([2, 16]);
    expect(r.controls.twist).toBeCloseTo(-1, 4);
    const again = describePad(pad([0, 0, 0, 0]), r);
    expect(again).toBe(r);
    expect(r.axes).toEqual([0, 0, 0, 0]);
    expect(r.pressed).toEqual([]);
  });

  it('touch sticks share the table: screen right = toes, screen down = crouch', () => {
    const c = sticksToControls(1, 1, -1, 1);
    for (const ch of RIDE_CHANNELS) expect(c[ch]).toBeCloseTo(Math.SQRT1_2, 12);
    expect(RIDE_STICKS.flatMap((s) => [s.x.channel, s.y.channel]).sort()).toEqual([...RIDE_CHANNELS].sort());
  });
});

describe('PressTracker', () => {
  it('a held button is one press (its down edge), released and pressed again is another', () => {
    const t = new PressTracker();
    const presses: RidePress[] = [];
    const states = [false, true, true, true, false, false, true, true];
    states.forEach((down, i) => {
      const p = t.sample('pad0:2', 'back-grab', down, i * 1000);
      if (p) presses.push(p);
    });
    expect(presses).toHaveLength(2);
  });

  it('first press y = 0.3; each repeat within 0.5 s adds 0.35, up to 1', () => {
    const t = new PressTracker();
    expect(t.press('back-grab', 0)).toEqual({ action: 'back-grab', y: 0.3 });
    expect(t.press('back-grab', 400).y).toBe(0.65);
    expect(t.press('back-grab', 800).y).toBe(1);
    expect(t.press('back-grab', 1200).y).toBe(1);
    // The window runs from the previous press, not the first: a slow one starts again.
    expect(t.press('back-grab', 1701).y).toBe(0.3);
    expect(t.press('back-grab', 2201).y).toBe(0.65); // exactly 0.5 s counts
  });

  it('repeats chain per action', () => {
    const t = new PressTracker();
    t.press('back-grab', 0);
    expect(t.press('front-grab', 100).y).toBe(0.3);
    expect(t.press('back-grab', 200).y).toBe(0.65);
    expect(t.press('front-grab', 300).y).toBe(0.65);
  });

  it('edges from a stubbed pad: mashing X gives faster grabs', () => {
    const t = new PressTracker();
    const ys: number[] = [];
    const frames = [[], [2], [2], [], [2], [], [2], [2], []];
    frames.forEach((pressed, f) => {
      const p = pad([0, 0, 0, 0], pressed);
      for (const b of RIDE_BUTTONS) {
        const press = t.sample(`pad0:${b.index}`, b.action, p.buttons[b.index].pressed, f * 100);
        if (press) ys.push(press.y);
      }
    });
    expect(ys).toEqual([0.3, 0.65, 1]);
  });

  it('releaseAll: a button still held after its pad came back presses again', () => {
    const t = new PressTracker();
    expect(t.sample('pad0:0', 'crouch', true, 0)).not.toBeNull();
    expect(t.sample('pad0:0', 'crouch', true, 16)).toBeNull();
    t.releaseAll('pad0:');
    expect(t.sample('pad0:0', 'crouch', true, 5000)).toEqual({ action: 'crouch', y: 0.3 });
  });
});

describe('keyboard', () => {
  it('WASD is the left stick, the arrows the right, with the pad\'s signs', () => {
    const k = (...codes: string[]) => readKeyboard(new Set(codes));
    expect(k('KeyD')).toEqual({ lean: 1, crouch: 0, bend: 0, twist: 0 });
    expect(k('KeyA').lean).toBe(-1);
    expect(k('KeyS').crouch).toBe(1);
    expect(k('KeyW').crouch).toBe(-1);
    expect(k('ArrowDown').bend).toBe(1);
    expect(k('ArrowUp').bend).toBe(-1);
    expect(k('ArrowLeft').twist).toBe(1);
    expect(k('ArrowRight').twist).toBe(-1);
    expect(k('KeyA', 'KeyD')).toEqual({ lean: 0, crouch: 0, bend: 0, twist: 0 });
    expect(k('KeyD', 'KeyS', 'ArrowLeft', 'ArrowDown')).toEqual({ lean: 1, crouch: 1, bend: 1, twist: 1 });
    expect(k('KeyJ', 'Space', 'KeyQ')).toEqual({ lean: 0, crouch: 0, bend: 0, twist: 0 });
  });

  it('J back grab, K front grab, L crouch (Space stays play / pause); each code once in the table', () => {
    expect(rideKey('KeyJ')?.action).toBe('back-grab');
    expect(rideKey('KeyK')?.action).toBe('front-grab');
    expect(rideKey('KeyL')?.action).toBe('crouch');
    expect(rideKey('Space')).toBeUndefined();
    expect(rideKey('KeyQ')).toBeUndefined();
    expect(new Set(RIDE_KEYS.map((k) => k.code)).size).toBe(RIDE_KEYS.length);
    for (const k of RIDE_KEYS) expect(!!k.action !== !!k.channel).toBe(true);
  });

  it('the keys and the pad agree on every channel\'s + direction', () => {
    for (const s of RIDE_STICKS) {
      for (const [axis, dir] of [[s.x, 'x'], [s.y, 'y']] as const) {
        const plusKey = RIDE_KEYS.find((k) => k.channel === axis.channel && k.value === 1)!;
        expect(readKeyboard(new Set([plusKey.code]))[axis.channel]).toBe(1);
        const axes = [0, 0, 0, 0];
        axes[dir === 'x' ? s.xAxis : s.yAxis] = axis.sign;
        expect(readGamepad(pad(axes))[axis.channel]).toBe(1);
      }
    }
  });

  it('fields keep their keys; a focused button keeps Space only', () => {
    expect(keepsKeys({ tagName: 'INPUT' } as unknown as EventTarget, 'KeyW')).toBe(true);
    expect(keepsKeys({ tagName: 'textarea' } as unknown as EventTarget, 'KeyW')).toBe(true);
    expect(keepsKeys({ tagName: 'SELECT' } as unknown as EventTarget, 'ArrowDown')).toBe(true);
    expect(keepsKeys({ tagName: 'DIV', isContentEditable: true } as unknown as EventTarget, 'KeyA')).toBe(true);
    expect(keepsKeys({ tagName: 'BUTTON' } as unknown as EventTarget, 'Space')).toBe(true);
    expect(keepsKeys({ tagName: 'BUTTON' } as unknown as EventTarget, 'KeyL')).toBe(false);
    expect(keepsKeys({ tagName: 'BODY' } as unknown as EventTarget, 'Space')).toBe(false);
    expect(keepsKeys(null, 'Space')).toBe(false);
  });
});

describe('KeyRamp', () => {
  it('reaches its target at its rate and stops there, without overshoot', () => {
    const ramp = new KeyRamp(6);
    const target: RideControls = { lean: 1, crouch: -1, bend: 0.5, twist: 0 };
    const dt = 1 / 60;
    let steps = 0;
    let prev = 0;
    while (ramp.value.lean < 1 && steps < 100) {
      ramp.update(target, dt);
      steps++;
      expect(ramp.value.lean).toBeGreaterThan(prev);
      expect(ramp.value.lean).toBeLessThanOrEqual(1);
      expect(ramp.value.crouch).toBeGreaterThanOrEqual(-1);
      expect(ramp.value.bend).toBeLessThanOrEqual(0.5);
      prev = ramp.value.lean;
    }
    // 1 / 6 s at 60 Hz: 10 frames (11 allowing for rounding).
    expect(steps).toBeGreaterThanOrEqual(10);
    expect(steps).toBeLessThanOrEqual(11);
    for (let i = 0; i < 10; i++) ramp.update(target, dt);
    expect(ramp.value).toEqual(target);
  });

  it('moves at most rate * dt, lands exactly on the target with a long frame, and goes back to 0', () => {
    const ramp = new KeyRamp(6);
    ramp.update({ lean: 1, crouch: 0, bend: 0, twist: 0 }, 0.05);
    expect(ramp.value.lean).toBeCloseTo(0.3, 12);
    ramp.update({ lean: -1, crouch: 0, bend: 0, twist: 0 }, 10);
    expect(ramp.value.lean).toBe(-1);
    ramp.update({ lean: 0, crouch: 0, bend: 0, twist: 0 }, 1);
    expect(ramp.value.lean).toBe(0);
  });

  it('reuses its output object and ignores bad dt', () => {
    const ramp = new KeyRamp();
    const a = ramp.update({ lean: 1, crouch: 0, bend: 0, twist: 0 }, 0.01);
    const b = ramp.update({ lean: 1, crouch: 0, bend: 0, twist: 0 }, NaN);
    expect(b).toBe(a);
    expect(b).toBe(ramp.value);
    expect(b.lean).toBeCloseTo(0.06, 12);
    ramp.update({ lean: 1, crouch: 0, bend: 0, twist: 0 }, -1);
    expect(b.lean).toBeCloseTo(0.06, 12);
  });
});
