// The page's modes and a retiming run: normal can go to retime or optimize and back, one never
// turns into the other; a retiming run places the events in their order, one press at a time.
import { describe, expect, it } from 'vitest';
import type { MotionEvent } from '../web/src/model/motion';
import { Modes, TRANSITIONS } from '../web/src/app/Modes';
import { RetimeRun } from '../web/src/app/RetimeRun';

const DT = 0.002;
const ev = (t: number, action: string): MotionEvent => ({ t, action, x: 0.5, y: 0.5 });
const TAKE = [ev(0, 'stand-forward'), ev(0.5, 'crouch-forward'), ev(1.5, 'takeoff-forward'), ev(1.8, 'pike')];
const run = () => RetimeRun.start(TAKE, DT)!;

describe('modes', () => {
  it('normal -> retime -> normal, and normal -> optimize -> normal', () => {
    const m = new Modes();
    expect(m.mode).toBe('normal');
    const r = run();
    expect(m.startRetime(r)).toBe(true);
    expect(m.mode).toBe('retime');
    expect(m.retime).toBe(r);
    expect(m.finish('retime')).toBe(true);
    expect([m.mode, m.retime]).toEqual(['normal', null]);
    expect(m.startOptimize()).toBe(true);
    expect(m.optimizing).toBe(true);
    expect(m.finish('optimize')).toBe(true);
    expect(m.mode).toBe('normal');
  });

  it('refuses an illegal transition and stays where it was', () => {
    const m = new Modes();
    m.startOptimize();
    expect(m.can('retime')).toBe(false);
    expect(m.startRetime(run())).toBe(false);
    expect([m.mode, m.retime]).toEqual(['optimize', null]);
    const n = new Modes();
    const r = run();
    n.startRetime(r);
    expect(n.startOptimize()).toBe(false);
    expect(n.startRetime(run())).toBe(false); // not a second run over the first
    expect([n.mode, n.retime]).toEqual(['retime', r]);
  });

  it('a stale end (of a mode the page is not in) changes nothing', () => {
    const m = new Modes();
    m.startRetime(run());
    expect(m.finish('optimize')).toBe(false);
    expect(m.mode).toBe('retime');
    expect(new Modes().finish('retime')).toBe(false);
  });

  it('every mode can get back to normal, and normal is the only way between modes', () => {
    for (const [from, to] of Object.entries(TRANSITIONS)) {
      if (from !== 'normal') expect(to).toEqual(['normal']);
    }
  });
});

describe('a retiming run', () => {
  it('nothing after t = 0 means nothing to retime', () => {
    expect(RetimeRun.start([ev(0, 'stand-forward')], DT)).toBeNull();
  });

  it('each press places the next event in the original order; t = 0 events keep their time', () => {
    const r = run();
    expect(r.fixed).toBe(1);
    expect(r.startEvents).toEqual([TAKE[0]]);
    const worker: MotionEvent[] = [TAKE[0]];
    for (const [k, t] of [0.42, 1.3].entries()) {
      const p = r.press(Math.round(t / DT))!;
      expect(p.event.action).toBe(TAKE[k + 1].action);
      expect(p.step).toBe(Math.round(t / DT));
      worker.push({ ...p.event, t });
      expect(r.pressed(worker)).toBeNull();
    }
    expect(r.complete).toBe(false);
    const last = r.press(810)!;
    expect(last.event.action).toBe('pike');
    expect(r.complete).toBe(true);
    expect(r.press(900)).toBeNull(); // nothing left to place
    r.pressed([...worker, { ...last.event, t: 1.62 }]);
    expect(r.end()).toBe(true);
    const out = r.result();
    expect(out.events.map((e) => [e.action, e.t])).toEqual([['stand-forward', 0], ['crouch-forward', 0.42], ['takeoff-forward', 1.3], ['pike', 1.62]]);
    expect([out.done, out.rest]).toEqual([3, 0]);
  });

  it('presses made while one is in flight wait in order with their own steps, and none is dropped', () => {
    const r = run();
    const first = r.press(200)!;
    expect(r.press(203)).toBeNull(); // queued, not dropped
    expect(r.press(207)).toBeNull();
    expect(r.complete).toBe(true);
    expect(r.end()).toBe(false); // waits for the queued ones
    const second = r.pressed([TAKE[0], { ...first.event, t: 0.4 }])!;
    expect([second.event.action, second.step]).toEqual([TAKE[2].action, 203]);
    const third = r.pressed([TAKE[0], { ...first.event, t: 0.4 }, { ...second.event, t: 0.406 }])!;
    expect([third.event.action, third.step]).toEqual([TAKE[3].action, 207]);
    expect(r.pressed([TAKE[0], { ...first.event, t: 0.4 }, { ...second.event, t: 0.406 }, { ...third.event, t: 0.414 }])).toBeNull();
    expect(r.end()).toBe(true);
    expect(r.result().events.map((e) => e.t)).toEqual([0, 0.4, 0.406, 0.414]);
  });

  it('two presses at the same step (the clock on screen stood still) get two steps, in order', () => {
    const r = run();
    expect(r.press(265)!.step).toBe(265);
    expect(r.press(265)).toBeNull(); // queued behind the first
    expect(r.press(260)).toBeNull(); // read from an older frame: still after the one before
    const second = r.pressed([TAKE[0], { ...TAKE[1], t: 0.53 }])!;
    expect(second.step).toBe(266);
    expect(r.pressed([TAKE[0], { ...TAKE[1], t: 0.53 }, { ...TAKE[2], t: 0.532 }])!.step).toBe(267);
  });

  it('a press at t = 0 goes one step after the fixed events', () => {
    expect(run().press(0)!.step).toBe(1);
  });

  it('when the run ends early the rest keep their order after the last placed event', () => {
    const r = run();
    const e = r.press(850)!.event;
    r.pressed([TAKE[0], { ...e, t: 1.7 }]);
    expect(r.end()).toBe(true);
    const out = r.result();
    expect(out.events.map((x) => x.t)).toEqual([0, 1.7, 1.7, 1.8]);
    expect(out.events.map((x) => x.action)).toEqual(TAKE.map((x) => x.action));
    expect([out.done, out.rest]).toEqual([1, 2]);
  });

  it('an end while a press is in flight waits for it', () => {
    const r = run();
    const e = r.press(200)!.event;
    expect(r.end()).toBe(false);
    expect(r.press(210)).toBeNull();
    r.pressed([TAKE[0], { ...e, t: 0.4 }]);
    expect(r.complete).toBe(true);
    expect(r.end()).toBe(true);
  });

  it('the timeline shows the placed events, then the waiting ones at their old times', () => {
    const r = run();
    const e = r.press(800)!.event;
    r.pressed([TAKE[0], { ...e, t: 1.6 }]);
    expect(r.events.map((x) => [x.action, x.t])).toEqual([['stand-forward', 0], ['takeoff-forward', 1.5], ['crouch-forward', 1.6], ['pike', 1.8]]);
  });
});
