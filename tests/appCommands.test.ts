// The page's commands without a browser (Transport, EditCommands, RetimeCommands, wired as App.ts
// wires them): what each command sends the worker, what it leaves in the take and its undo history,
// and what the page tells the user. The worker's answers are played by hand (tests/appHarness.ts).
import { beforeAll, describe, expect, it } from 'vitest';
import type { SceneBundle } from '../web/src/model/bundle';
import { DT, ev, frame, harness, TAKE } from './appHarness';
import { platformBundle } from './helpers';

let bundle: SceneBundle;
beforeAll(async () => {
  bundle = await platformBundle();
});

/** A page with TAKE loaded and simulated, paused at t = 0. */
function loaded() {
  const h = harness(bundle);
  h.ready(TAKE);
  h.worker({ op: 'take', rev: h.state.edits.revision, events: TAKE, steps: 2500, stateHash: 'aaaaaaaaaaaaaaaa', blownUp: false, metrics: { cost: 0.4, submerged: 2 }, verdict: null, resumedFrom: 0, wallMs: 1, ghostSteps: 0, tracks: [], splash: null, overlay: null as never, complete: true });
  h.sim.sent = [];
  return h;
}

describe('transport', () => {
  it('Play at the end of a finished take replays it from t = 0', () => {
    const h = loaded();
    h.worker(frame(2500, 'step', true));
    expect(h.state.finished).toBe(true);
    h.transport.togglePlay();
    expect(h.sim.sent).toEqual([{ op: 'seek', step: 0 }]);
    expect([h.state.playing, h.state.finished]).toEqual([true, false]);
    expect(h.display.lastSaid).toBe('Playing.');
    h.transport.togglePlay();
    expect(h.state.playing).toBe(false);
    expect(h.display.lastSaid).toBe('Paused.');
  });

  it('Play does nothing before the simulation is ready or after it failed', () => {
    const h = harness(bundle);
    h.transport.togglePlay();
    expect(h.state.playing).toBe(false);
    h.ready();
    h.worker({ op: 'error', kind: 'abort', message: 'wasm abort', fatal: true });
    h.transport.togglePlay();
    expect(h.state.playing).toBe(false);
    expect(h.sim.sent).toEqual([]);
  });

  it('arrows step frames of 1/60 s (Shift: 10), paused and clamped to the take; End goes to its end', () => {
    const h = loaded();
    h.worker(frame(1000, 'step'));
    h.state.playing = true;
    const per = Math.round(1 / 60 / DT);
    h.transport.stepFrames(1);
    expect(h.state.playing).toBe(false);
    expect(h.sim.sent).toEqual([{ op: 'seek', step: 1000 + per }]);
    // While that seek is out, the next step counts from where the playhead is going.
    h.transport.stepFrames(-10);
    h.worker(frame(1000 + per, 'seek'));
    expect(h.sim.last('seek')).toEqual({ op: 'seek', step: 1000 + per - 10 * per });
    h.worker(frame(1000 - 9 * per, 'seek'));
    h.transport.stepFrames(-1000);
    expect(h.sim.last('seek')).toEqual({ op: 'seek', step: 0 });
    h.worker(frame(0, 'seek'));
    h.transport.toEnd();
    expect(h.sim.last('seek')).toEqual({ op: 'seek', step: 2500 });
  });

  it('J, K, L: play backward, pause, play forward; again doubles the rate up to 4x; backward play stops at t = 0', () => {
    const h = loaded();
    h.worker(frame(500, 'step'));
    h.transport.shuttle(2);
    expect([h.state.playing, h.state.reverse, h.state.clock.rate]).toEqual([true, false, 1]);
    h.transport.shuttle(2);
    h.transport.shuttle(2);
    h.transport.shuttle(2);
    expect(h.state.clock.rate).toBe(4);
    expect(h.display.lastSaid).toBe('Playing forward at 4x.');
    h.transport.shuttle(0);
    expect([h.state.playing, h.state.reverse, h.state.clock.rate]).toEqual([true, true, 1]);
    h.transport.reverseBy(100);
    expect(h.sim.last('seek')).toEqual({ op: 'seek', step: 400 });
    h.worker(frame(400, 'seek'));
    h.transport.reverseBy(1000);
    expect(h.sim.last('seek')).toEqual({ op: 'seek', step: 0 });
    expect([h.state.playing, h.state.reverse]).toEqual([false, false]);
    h.transport.shuttle(2);
    h.transport.shuttle(1);
    expect([h.state.playing, h.state.reverse, h.state.clock.rate]).toEqual([false, false, 1]);
    expect(h.display.lastSaid).toBe('Paused.');
  });

  it('typed fields set the selected event: t snapped and kept between its neighbours, x and y within [0, 1]', () => {
    const h = loaded();
    h.editing.select(2, true);
    h.editing.setFields(2, { t: 1.2345 });
    expect(h.sim.last('setEvents')!.events[2]).toMatchObject({ action: 'takeoff-forward', t: 1.234 });
    h.resimulated();
    h.editing.setFields(2, { t: 9 }); // past the next event: stops at its time
    expect(h.sim.last('setEvents')!.events[2].t).toBe(1.8);
    h.resimulated();
    h.editing.setFields(2, { x: 1.7, y: -3 });
    expect(h.sim.last('setEvents')!.events[2]).toMatchObject({ x: 1, y: 0 });
    h.resimulated();
    const n = h.sim.count('setEvents');
    h.editing.setFields(0, { t: 0.3 }); // the t = 0 event keeps its time
    expect(h.sim.count('setEvents')).toBe(n);
    expect(h.state.edits.undoDepth).toBe(3);
  });

  it('Ctrl+C copies the selected event and Ctrl+V records it at the playhead', () => {
    const h = loaded();
    h.editing.paste();
    expect(h.display.lastSaid).toContain('Nothing copied yet');
    h.editing.select(3, true);
    h.editing.copy();
    h.playhead.t = 1.0;
    h.editing.paste();
    expect(h.sim.last('setAction')).toMatchObject({ action: 'pike', x: TAKE[3].x, y: TAKE[3].y, live: false, step: 500 });
  });

  it('[ and ] set a loop at the playhead; playing past its end wraps to its start; \\ clears it', () => {
    const h = loaded();
    h.worker(frame(100, 'step'));
    h.transport.setLoop('from');
    expect(h.state.loop).toEqual({ from: 100, to: 2500 }); // the end defaults to the take's
    h.worker(frame(400, 'step'));
    h.transport.setLoop('to');
    expect(h.state.loop).toEqual({ from: 100, to: 400 });
    h.state.playing = true;
    h.worker(frame(390, 'step'));
    h.transport.wrapLoop();
    expect(h.sim.count('seek')).toBe(0);
    h.worker(frame(404, 'step'));
    h.transport.wrapLoop();
    expect(h.sim.last('seek')).toEqual({ op: 'seek', step: 100 });
    h.transport.setLoop('clear');
    expect(h.state.loop).toBeNull();
    expect(h.display.calls.filter((c) => c === 'showLoop')).toHaveLength(3);
  });

  it('a fast scrub keeps one seek in flight and then sends only the latest wanted step', () => {
    const h = loaded();
    h.transport.scrub(0.5, false);
    h.transport.scrub(0.6, false);
    h.transport.scrub(0.7, false);
    expect(h.sim.sent).toEqual([{ op: 'seek', step: 250 }]);
    h.worker(frame(250, 'seek'));
    expect(h.sim.sent).toEqual([{ op: 'seek', step: 250 }, { op: 'seek', step: 350 }]);
    h.worker(frame(350, 'seek'));
    expect(h.sim.count('seek')).toBe(2); // nothing left to send
  });

  it('scrubbing pauses playback while dragging, resumes it on release, and stops at the take end', () => {
    const h = loaded();
    h.state.playing = true;
    h.transport.scrub(1, false);
    expect(h.state.playing).toBe(false);
    h.worker(frame(500, 'seek'));
    h.transport.scrub(99, true);
    expect(h.sim.last('seek')).toEqual({ op: 'seek', step: 2500 });
    expect(h.state.playing).toBe(true);
    expect(h.display.lastSaid).toBe('Playhead at 5.000 s (the end of the simulated take).');
  });

  it('Reset during a retiming run cancels it: the events keep their times', () => {
    const h = loaded();
    h.retiming.toggle();
    expect(h.state.modes.mode).toBe('retime');
    h.transport.reset();
    expect(h.state.modes.mode).toBe('normal');
    expect(h.state.events).toEqual(TAKE);
    expect(h.state.playing).toBe(false);
    expect(h.sim.last('setEvents')!.events).toEqual(TAKE);
    expect(h.display.lastSaid).toBe('Playhead at t = 0. The take is kept: Play replays it.');
  });

  it('speed takes only the listed speeds', () => {
    const h = loaded();
    h.transport.setSpeed(0.25);
    expect([h.state.clock.speed, h.display.speed]).toEqual([0.25, 0.25]);
    expect(h.display.lastSaid).toBe('Speed 0.25× (slow motion).');
    h.transport.setSpeed(3);
    expect(h.state.clock.speed).toBe(0.25);
  });
});

describe('edit commands', () => {
  it('dragging a marker is one undoable edit the worker resimulates; undo and redo send the events back', () => {
    const h = loaded();
    h.editing.move(2, 1.45);
    const moved = h.sim.last('setEvents')!;
    expect(moved.events.map((e) => e.t)).toEqual([0, 0.5, 1.45, 1.8]);
    expect(h.state.takeHash).toBeNull(); // pending until the resimulated take comes back
    expect([h.state.selected, h.state.armed]).toEqual([2, true]);
    expect(h.display.lastSaid).toBe('Moved “takeoff forward” from 1.500 s to 1.450 s; resimulating.');
    h.resimulated('bbbbbbbbbbbbbbbb');
    expect(h.state.takeHash).toBe('bbbbbbbbbbbbbbbb');
    h.editing.undo();
    const undone = h.sim.last('setEvents')!;
    expect(undone.events).toEqual(TAKE);
    expect(undone.rev).toBeGreaterThan(moved.rev);
    expect(h.display.lastSaid).toBe('Undid: move “takeoff forward” to 1.450 s.');
    h.editing.redo();
    expect(h.sim.last('setEvents')!.events[2].t).toBe(1.45);
    h.editing.redo();
    expect(h.display.lastSaid).toBe('Nothing to redo.');
  });

  it('a press while paused asks the worker to insert the event at the playhead step', () => {
    const h = loaded();
    h.playhead.t = 1.7;
    h.editing.press('tuck', 0.3, 0.6, false);
    expect(h.sim.sent).toEqual([{ op: 'setAction', action: 'tuck', x: 0.3, y: 0.6, live: false, rev: h.state.edits.revision, step: 850 }]);
    expect(h.state.takeHash).toBeNull();
    expect(h.display.lastSaid).toBe('Inserted “tuck” at 1.700 s (x 0.30, y 0.60); resimulating.');
    // The worker's take with the event inserted: it is selected, and one undo removes it.
    const withTuck = [...TAKE.slice(0, 3), ev(1.7, 'tuck', 0.3, 0.6), TAKE[3]];
    h.worker({ op: 'take', rev: h.state.edits.revision, events: withTuck, steps: 2500, stateHash: 'cccccccccccccccc', blownUp: false, metrics: { cost: 1 }, verdict: null, resumedFrom: 0, wallMs: 1, ghostSteps: 0, tracks: [], splash: null, overlay: null as never, complete: true });
    expect(h.state.events).toEqual(withTuck);
    expect(h.state.selected).toBe(3);
    h.editing.undo();
    expect(h.state.events).toEqual(TAKE);
  });

  it('a press while playing goes to the worker live; at the end of the take it is refused', () => {
    const h = loaded();
    h.state.playing = true;
    h.playhead.t = 0.9;
    h.editing.press('pike', 0.5, 0.5, false);
    expect(h.sim.last('setAction')).toMatchObject({ live: true, step: 450 });
    h.state.playing = false;
    h.worker(frame(2500, 'step', true));
    h.sim.sent = [];
    h.editing.press('pike', 0.5, 0.5, false);
    expect(h.sim.sent).toEqual([]);
    expect(h.display.lastSaid).toContain('at the end of the take');
  });

  it('a press in the armed event\'s own button changes its parameters, not adds one', () => {
    const h = loaded();
    h.editing.select(2, true);
    h.editing.press('takeoff-forward', 0.2, 0.65, false);
    expect(h.sim.count('setAction')).toBe(0);
    expect(h.sim.last('setEvents')!.events).toEqual([TAKE[0], TAKE[1], ev(1.5, 'takeoff-forward', 0.2, 0.65), TAKE[3]]);
    expect(h.state.edits.undoLabel).toBe('change “takeoff forward”’s parameters');
    // In another button it records a new event (the worker computes where).
    h.editing.press('tuck', 0.5, 0.5, false);
    expect(h.sim.count('setAction')).toBe(1);
  });

  it('delete removes the selected event; without a selection it says what to do', () => {
    const h = loaded();
    h.editing.deleteSelected();
    expect(h.sim.sent).toEqual([]);
    expect(h.display.lastSaid).toBe('Select an event on the timeline first, then delete it.');
    h.editing.select(3, true);
    h.editing.deleteSelected();
    expect(h.sim.last('setEvents')!.events).toEqual(TAKE.slice(0, 3));
    expect(h.state.selected).toBe(-1);
    h.editing.undo();
    expect(h.state.events).toEqual(TAKE);
  });

  it('clear removes every event and puts the playhead at 0; undo brings them back', () => {
    const h = loaded();
    h.state.playing = true;
    h.editing.clear();
    expect(h.sim.sent).toEqual([{ op: 'setEvents', events: [], rev: h.state.edits.revision, ghost: false }, { op: 'seek', step: 0 }]);
    expect(h.state.playing).toBe(false);
    expect(h.display.lastSaid).toContain('All events removed');
    h.editing.undo();
    expect(h.state.events).toEqual(TAKE);
  });

  it('after the simulation failed, clear is refused: the events stay, no seek, no "All events removed"', () => {
    const h = loaded();
    h.worker({ op: 'error', kind: 'abort', message: 'The simulation aborted', fatal: true });
    const said = h.display.said.length;
    h.editing.clear();
    expect(h.sim.sent).toEqual([]);
    expect(h.state.events).toEqual(TAKE);
    expect(h.state.edits.undoDepth).toBe(0);
    expect(h.display.said.length).toBe(said);
  });

  it('after the simulation failed, a drag and Delete are refused too, and neither claims it happened', () => {
    const h = loaded();
    h.editing.select(2, true);
    h.worker({ op: 'error', kind: 'abort', message: 'The simulation aborted', fatal: true });
    const said = h.display.said.length;
    h.editing.move(2, 1.2);
    h.editing.deleteSelected();
    expect(h.sim.sent).toEqual([]);
    expect(h.state.events).toEqual(TAKE);
    expect(h.state.edits.undoDepth).toBe(0);
    expect(h.display.said.slice(said).filter((m) => /Moved|Deleted/.test(m))).toEqual([]);
  });

  it('edits are refused while retiming: a press says to use Space, a drag snaps back', () => {
    const h = loaded();
    h.retiming.toggle();
    h.sim.sent = [];
    h.editing.press('pike', 0.5, 0.5, false);
    expect(h.display.lastSaid).toBe('Retiming: press Space for the next event (Esc cancels).');
    h.editing.move(2, 1.2);
    h.editing.deleteSelected();
    h.editing.redo();
    expect(h.sim.sent).toEqual([]);
  });
});

describe('retime commands', () => {
  it('T replays only the t = 0 events; each Space gives the next event the playhead\'s time; the result is one edit', () => {
    const h = loaded();
    const undoBefore = h.state.edits.undoDepth;
    h.retiming.toggle();
    expect(h.sim.last('retime')!.events).toEqual([TAKE[0]]);
    expect([h.state.modes.mode, h.state.playing, h.state.takeHash]).toEqual(['retime', true, null]);
    const times = [0.42, 1.3, 1.62];
    for (let k = 0; k < times.length; k++) {
      h.playhead.t = times[k];
      h.retiming.next();
      const p = h.sim.last('setAction')!;
      expect(p).toMatchObject({ action: TAKE[k + 1].action, live: true, step: Math.round(times[k] / DT) });
      expect(h.sim.count('setAction')).toBe(k + 1);
      const events = [TAKE[0], ...times.slice(0, k + 1).map((t, i) => ({ ...TAKE[i + 1], t }))];
      h.worker({ op: 'events', rev: p.rev, events, added: events.at(-1)!, index: k + 1 });
    }
    expect(h.state.modes.mode).toBe('normal');
    expect(h.sim.last('setEvents')!.events.map((e) => e.t)).toEqual([0, ...times]);
    expect(h.state.edits.undoDepth).toBe(undoBefore + 1);
    expect(h.display.lastSaid).toBe('Retimed all 3 events. Undo (Ctrl+Z) restores the old timing.');
    h.editing.undo();
    expect(h.state.events).toEqual(TAKE);
  });

  it('Space presses made before the worker answered are not dropped: each goes out in turn with its own time', () => {
    const h = loaded();
    h.retiming.toggle();
    h.playhead.t = 0.42;
    h.retiming.next();
    h.playhead.t = 0.426; // two more presses within a few ms, before the first answer
    h.retiming.next();
    h.playhead.t = 0.432;
    h.retiming.next();
    expect(h.sim.count('setAction')).toBe(1);
    const p1 = h.sim.last('setAction')!;
    const e1 = [TAKE[0], { ...TAKE[1], t: 0.42 }];
    h.worker({ op: 'events', rev: p1.rev, events: e1, added: e1[1], index: 1 });
    expect(h.sim.last('setAction')).toMatchObject({ action: TAKE[2].action, step: Math.round(0.426 / DT) });
    const e2 = [...e1, { ...TAKE[2], t: 0.426 }];
    h.worker({ op: 'events', rev: p1.rev, events: e2, added: e2[2], index: 2 });
    expect(h.sim.last('setAction')).toMatchObject({ action: TAKE[3].action, step: Math.round(0.432 / DT) });
    const e3 = [...e2, { ...TAKE[3], t: 0.432 }];
    h.worker({ op: 'events', rev: p1.rev, events: e3, added: e3[3], index: 3 });
    expect(h.state.modes.mode).toBe('normal');
    expect(h.sim.last('setEvents')!.events.map((e) => e.t)).toEqual([0, 0.42, 0.426, 0.432]);
  });

  it('a replay that ends before every event was placed keeps the rest after the last placed one', () => {
    const h = loaded();
    h.retiming.toggle();
    h.playhead.t = 1.9;
    h.retiming.next();
    const p = h.sim.last('setAction')!;
    const events = [TAKE[0], { ...TAKE[1], t: 1.9 }];
    h.worker({ op: 'events', rev: p.rev, events, added: events[1], index: 1 });
    h.state.playing = true;
    h.worker(frame(2500, 'step', true));
    expect(h.state.modes.mode).toBe('normal');
    expect(h.sim.last('setEvents')!.events.map((e) => e.t)).toEqual([0, 1.9, 1.9, 1.9]);
    expect(h.display.lastSaid).toContain('Retimed 1 of 3 events');
  });

  it('cancelling (T again, or undo) keeps the old times and puts the playhead at 0', () => {
    for (const how of ['toggle', 'undo'] as const) {
      const h = loaded();
      h.retiming.toggle();
      h.playhead.t = 0.3;
      h.retiming.next();
      if (how === 'toggle') h.retiming.toggle();
      else h.editing.undo();
      expect(h.state.modes.mode).toBe('normal');
      expect(h.state.events).toEqual(TAKE);
      expect(h.sim.last('setEvents')!.events).toEqual(TAKE);
      expect(h.sim.last('seek')).toEqual({ op: 'seek', step: 0 });
      expect(h.state.edits.undoDepth).toBe(0);
      expect(h.display.lastSaid).toBe('Retiming cancelled: the events keep their old times.');
    }
  });

  it('a take with nothing after t = 0 has nothing to retime; a failed simulation refuses to', () => {
    const h = harness(bundle);
    h.ready([TAKE[0]]);
    h.retiming.toggle();
    expect(h.state.modes.mode).toBe('normal');
    expect(h.display.lastSaid).toBe('Nothing to retime: record some events after t = 0 first.');
    const f = loaded();
    f.worker({ op: 'error', kind: 'abort', message: 'aborted', fatal: true });
    f.retiming.toggle();
    expect(f.state.modes.mode).toBe('normal');
    expect(f.sim.sent).toEqual([]);
  });

  it('a clear or a load ends an optimization (its workers are stopped)', () => {
    const h = loaded();
    h.state.modes.startOptimize();
    h.editing.clear();
    expect(h.optimizeCancels.n).toBe(1);
  });
});
