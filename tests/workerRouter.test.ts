// The worker's messages routed into the page (WorkerRouter): a loaded take, resimulated takes
// (stale ones ignored), live presses, a run's end, refused edits withdrawn and errors, with what
// the user sees of each. The worker is played by hand (tests/appHarness.ts).
import { beforeAll, describe, expect, it } from 'vitest';
import type { SceneBundle } from '../web/src/model/bundle';
import { firstDiff, READY_NOTE } from '../web/src/app/WorkerRouter';
import { ev, frame, harness, TAKE } from './appHarness';
import { platformBundle } from './helpers';

let bundle: SceneBundle;
beforeAll(async () => {
  bundle = await platformBundle();
});

const verdict = { code: '101B', name: 'forward dive pike', summary: '101B · forward dive pike' };

describe('worker router', () => {
  it('ready: the loaded take is on screen with its name and preset; a gallery pick plays at once', () => {
    const h = harness(bundle);
    h.state.pendingTake = { name: 'forward dive pike', duration: 5, preset: 3 };
    h.state.autoplay = true;
    h.ready(TAKE, 2500);
    expect(h.state.ready).toBe(true);
    expect(h.state.events).toEqual(TAKE);
    expect([h.display.takeName, h.display.marked, h.display.motionChoice]).toEqual(['forward dive pike', 3, '3']);
    expect(h.display.duration).toBe(5);
    expect(h.state.playing).toBe(true);
    expect(h.display.lastSaid).toBe('Playing.');
    expect(h.saves.n).toBe(1);
    // A load without autoplay and with a note (a restored motion) says the note once.
    h.state.restoredNote = 'Restored “x”.';
    h.ready(TAKE);
    expect([h.state.playing, h.display.lastSaid, h.state.restoredNote]).toEqual([false, 'Restored “x”.', null]);
    h.ready(TAKE);
    expect(h.display.lastSaid).toBe(READY_NOTE);
    expect(h.display.motionChoice).toBe('3'); // the take is still that preset
  });

  it('a resimulated take shows its hash and verdict; one for an older revision is ignored', () => {
    const h = harness(bundle);
    h.ready();
    h.editing.move(1, 0.45);
    const old = h.sim.last('setEvents')!;
    h.editing.move(1, 0.4);
    h.worker({ op: 'take', rev: old.rev, events: old.events, steps: 2500, stateHash: '1111111111111111', blownUp: false, metrics: { cost: 1, submerged: 2 }, verdict, resumedFrom: 0, wallMs: 1, ghostSteps: 0, tracks: [], splash: null, overlay: null as never, complete: true });
    expect(h.state.takeHash).toBeNull();
    expect(h.state.events[1].t).toBe(0.4);
    h.resimulated('2222222222222222');
    expect(h.state.takeHash).toBe('2222222222222222');
    expect(h.state.takeCost).toBe(0.5);
    expect(h.display.takeEnd).toBe(5);
  });

  it('an edited take that blows up says where and how to go back', () => {
    const h = harness(bundle);
    h.ready();
    h.editing.move(3, 1.7);
    const m = h.sim.last('setEvents')!;
    h.worker({ op: 'take', rev: m.rev, events: m.events, steps: 900, stateHash: '3333333333333333', blownUp: true, error: 'NaN in the torso', metrics: { cost: 0 }, verdict: null, resumedFrom: 0, wallMs: 1, ghostSteps: 0, tracks: [], splash: null, overlay: null as never, complete: true });
    expect(h.display.lastSaid).toBe('The edited take blows up at 1.800 s: NaN in the torso. Undo (Ctrl+Z) to go back.');
    expect(h.state.takeCost).toBeNull(); // no entry, no cost
  });

  it('a live press that came back cuts the take there and says what was recorded', () => {
    const h = harness(bundle);
    h.ready();
    h.state.playing = true;
    h.playhead.t = 1.0;
    h.editing.press('tuck', 0.25, 0.75, false);
    const p = h.sim.last('setAction')!;
    const events = [...TAKE.slice(0, 2), ev(1.0, 'tuck', 0.25, 0.75)];
    h.worker({ op: 'events', rev: p.rev, events, added: events[2], index: 2 });
    expect(h.state.events).toEqual(events);
    expect(h.state.selected).toBe(2);
    expect(h.display.lastSaid).toBe('Recorded “tuck” at 1.000 s (x 0.25, y 0.75) — going on live from there.');
    // The run reaches its end: the take is complete, with the run's hash and verdict.
    h.worker({ op: 'finished', stateHash: '4444444444444444', time: 5, stepCount: 2500, blownUp: false, metrics: { cost: 0.3, submerged: 2 }, verdict });
    expect([h.state.takeHash, h.state.finalHash, h.state.verdict?.code, h.state.takeCost]).toEqual(['4444444444444444', '4444444444444444', '101B', 0.3]);
    expect([h.state.playing, h.state.finished]).toEqual([false, true]);
    expect(h.display.lastSaid).toContain('Run finished at 5.000 s');
  });

  it('a refused edit is withdrawn: the events and the undo history are as before it', () => {
    const h = harness(bundle);
    h.ready();
    h.editing.move(2, 1.2);
    expect(h.state.edits.undoDepth).toBe(1);
    h.worker({ op: 'error', kind: 'sim', message: 'refused', fatal: false, op2: 'setEvents' });
    expect(h.state.events).toEqual(TAKE);
    expect(h.state.edits.undoDepth).toBe(0);
    expect(h.display.errors.at(-1)).toEqual({ message: 'refused', fatal: false });
    expect(h.state.lastError).toBe('refused');
  });

  it('a motion that cannot be loaded keeps the previous take and its place in the motion list', () => {
    const h = harness(bundle);
    h.state.pendingTake = { name: 'preset', preset: 2 };
    h.ready();
    h.state.ready = false; // a new load is under way
    h.state.pendingTake = { name: 'broken', preset: 5 };
    h.state.autoplay = true;
    h.worker({ op: 'error', kind: 'model', message: 'motions/x.json: events[2].x: above 1', fatal: false });
    expect(h.state.ready).toBe(true);
    expect([h.state.pendingTake, h.state.autoplay, h.display.motionChoice]).toEqual([null, false, '2']);
    expect(h.display.lastSaid).toBe('That motion could not be loaded; the previous take is still here.');
    const fresh = harness(bundle);
    fresh.worker({ op: 'error', kind: 'model', message: 'scene broken', fatal: false });
    expect(fresh.state.ready).toBe(false);
    expect(fresh.display.lastSaid).toBe('The scene could not be loaded.');
  });

  it('a fatal error stops playback and every command until a restart', () => {
    const h = harness(bundle);
    h.ready();
    h.state.playing = true;
    h.worker({ op: 'error', kind: 'abort', message: 'wasm abort', fatal: true });
    expect([h.state.fatal, h.state.playing, h.state.workerHasSim, h.state.usable]).toEqual([true, false, false, false]);
    expect(h.display.errors.at(-1)).toEqual({ message: 'wasm abort', fatal: true });
    h.editing.move(1, 0.3);
    h.editing.press('pike', 0.5, 0.5, false);
    expect(h.sim.sent).toEqual([]);
    // A fresh worker's ready recovers.
    h.ready();
    expect(h.state.usable).toBe(true);
  });

  it('frames: the take end, jumps, and the end of the take stops playback and commits a retiming run', () => {
    const h = harness(bundle);
    h.ready();
    h.worker(frame(10, 'step', false, 1200));
    h.worker(frame(0, 'seek', false, 1200));
    expect(h.frames).toEqual([{ time: 0.02, jump: false }, { time: 0, jump: true }]);
    expect(h.display.takeEnd).toBe(2.4);
    h.retiming.toggle();
    h.worker(frame(2500, 'step', true));
    expect([h.state.playing, h.state.finished, h.state.modes.mode]).toEqual([false, true, 'normal']);
    expect(h.state.edits.undoDepth).toBe(1); // the run, with no event placed, is one edit
    h.worker(frame(100, 'seek'));
    expect([h.state.finished, h.state.finalHash]).toEqual([false, null]);
  });

  it('firstDiff finds where two event lists part', () => {
    expect(firstDiff(TAKE, TAKE)).toBe(4);
    expect(firstDiff(TAKE, TAKE.slice(0, 2))).toBe(2);
    expect(firstDiff(TAKE, [TAKE[0], { ...TAKE[1], x: 0.6 }])).toBe(1);
  });
});
