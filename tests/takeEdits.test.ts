// Undo and redo over every kind of edit the page makes (TakeEdits is the page's one owner of the
// events, their revisions and the history): each edit is one entry, undo gives back exactly the
// events before it and redo the events after it, a refused edit leaves no entry and no trace.
import { describe, expect, it } from 'vitest';
import type { MotionEvent } from '../web/src/model/motion';
import { TakeEdits } from '../web/src/app/TakeEdits';

const ev = (t: number, action: string, x = 0.5, y = 0.5): MotionEvent => ({ t, action, x, y });
const START: MotionEvent[] = [ev(0, 'stand-forward'), ev(0.5, 'crouch-forward'), ev(1.5, 'takeoff-forward'), ev(1.8, 'pike')];

interface EditKind {
  kind: string;
  /** Makes the edit on `edits` (answering for the worker where it computes the events). */
  make(edits: TakeEdits): void;
  /** The events the edit must leave (computed here, independently of TakeEdits). */
  after: MotionEvent[];
}

const replaced = (i: number, e: MotionEvent) => START.map((x, k) => (k === i ? e : x));

const KINDS: EditKind[] = [
  { kind: 'drag a marker', make: (e) => e.change(replaced(2, ev(1.45, 'takeoff-forward')), 'move'), after: replaced(2, ev(1.45, 'takeoff-forward')) },
  { kind: 'nudge a marker by a step', make: (e) => e.change(replaced(3, ev(1.802, 'pike')), 'move'), after: replaced(3, ev(1.802, 'pike')) },
  { kind: 'change parameters', make: (e) => e.change(replaced(1, ev(0.5, 'crouch-forward', 0.2, 0.9)), 'change'), after: replaced(1, ev(0.5, 'crouch-forward', 0.2, 0.9)) },
  { kind: 'delete', make: (e) => e.change(START.filter((_, k) => k !== 1), 'delete'), after: START.filter((_, k) => k !== 1) },
  { kind: 'clear', make: (e) => e.change([], 'clear all events'), after: [] },
  {
    kind: 'retiming run',
    make: (e) => {
      e.bump(); // the run's live presses share one revision and make no entry
      e.change([START[0], ev(0.45, 'crouch-forward'), ev(1.4, 'takeoff-forward'), ev(1.7, 'pike')], 'retime the events');
    },
    after: [START[0], ev(0.45, 'crouch-forward'), ev(1.4, 'takeoff-forward'), ev(1.7, 'pike')],
  },
  { kind: 'optimize an event', make: (e) => e.change(replaced(3, ev(1.74, 'pike')), 'optimize'), after: replaced(3, ev(1.74, 'pike')) },
  {
    kind: 'paused insert',
    make: (e) => {
      const rev = e.request('record');
      e.accept(rev, [...START.slice(0, 3), ev(1.6, 'tuck'), START[3]]);
    },
    after: [...START.slice(0, 3), ev(1.6, 'tuck'), START[3]],
  },
  {
    kind: 'live record (the take is cut at the press)',
    make: (e) => {
      const rev = e.request('record');
      e.accept(rev, [...START.slice(0, 3), ev(1.65, 'tuck')]);
    },
    after: [...START.slice(0, 3), ev(1.65, 'tuck')],
  },
];

function loaded(): TakeEdits {
  const edits = new TakeEdits();
  edits.bump();
  edits.load(START);
  return edits;
}

describe('undo and redo', () => {
  for (const k of KINDS) {
    it(`${k.kind}: one entry, undone to the events before, redone to the events after`, () => {
      const edits = loaded();
      k.make(edits);
      expect(edits.events).toEqual(k.after);
      expect(edits.undoDepth).toBe(1);
      expect(edits.redoDepth).toBe(0);
      const before = edits.revision;
      const u = edits.undo()!;
      expect(u.events).toEqual(START);
      expect(edits.events).toEqual(START);
      expect(u.rev).toBeGreaterThan(before);
      expect([edits.undoDepth, edits.redoDepth]).toEqual([0, 1]);
      const r = edits.redo()!;
      expect(r.events).toEqual(k.after);
      expect(edits.events).toEqual(k.after);
      expect([edits.undoDepth, edits.redoDepth]).toEqual([1, 0]);
      expect(edits.undo()!.events).toEqual(START);
      expect(edits.undo()).toBeNull();
    });
  }

  it('a chain of every kind undoes step by step back to the start, and redoes forward again', () => {
    const edits = loaded();
    const states: MotionEvent[][] = [edits.events];
    for (const k of KINDS) {
      // Each kind applies to the current events: re-base its result on them where it replaces one.
      k.make(edits);
      states.push(edits.events);
    }
    expect(edits.undoDepth).toBe(KINDS.length);
    for (let i = states.length - 2; i >= 0; i--) expect(edits.undo()!.events).toEqual(states[i]);
    for (let i = 1; i < states.length; i++) expect(edits.redo()!.events).toEqual(states[i]);
  });

  it('a new edit after an undo drops the redo list', () => {
    const edits = loaded();
    edits.change([], 'clear');
    edits.undo();
    expect(edits.redoDepth).toBe(1);
    edits.change(START.slice(0, 2), 'delete');
    expect(edits.redoDepth).toBe(0);
    expect(edits.redo()).toBeNull();
  });
});

describe('refused and stale edits', () => {
  it('a refused change leaves no entry and the events as they were', () => {
    const edits = loaded();
    const r = edits.change([ev(1, 'pike'), ev(0.5, 'tuck')], 'move');
    expect(edits.refuse(r.rev)).toBe(true);
    expect(edits.events).toEqual(START);
    expect(edits.undoDepth).toBe(0);
  });

  it('a refused press leaves no entry, and an earlier edit stays undoable', () => {
    const edits = loaded();
    edits.change(START.slice(0, 3), 'delete');
    const rev = edits.request('record');
    expect(edits.refuse(rev)).toBe(true);
    expect(edits.events).toEqual(START.slice(0, 3));
    expect(edits.undoDepth).toBe(1);
    expect(edits.undo()!.events).toEqual(START);
  });

  it('only the newest revision can be refused, once', () => {
    const edits = loaded();
    const first = edits.change([], 'clear').rev;
    edits.change(START.slice(0, 1), 'delete');
    expect(edits.refuse(first)).toBe(false);
    expect(edits.undoDepth).toBe(2);
    expect(edits.refuse(edits.revision)).toBe(true);
    expect(edits.refuse(edits.revision)).toBe(false);
    expect(edits.events).toEqual([]);
  });

  it('ignores the worker\'s answer to an older revision', () => {
    const edits = loaded();
    const old = edits.request('record');
    edits.change([], 'clear');
    expect(edits.accept(old, [...START, ev(2, 'tuck')])).toBe(false);
    expect(edits.events).toEqual([]);
  });

  it('loading a take clears the history without a new revision', () => {
    const edits = loaded();
    edits.change([], 'clear');
    const rev = edits.bump();
    edits.load(START.slice(0, 2));
    expect(edits.revision).toBe(rev);
    expect([edits.undoDepth, edits.redoDepth]).toEqual([0, 0]);
    expect(edits.events).toEqual(START.slice(0, 2));
  });

  it('keeps at most maxDepth entries, dropping the oldest', () => {
    const edits = new TakeEdits(3);
    edits.load([]);
    for (let i = 1; i <= 5; i++) edits.change([ev(i, 'pike')], `edit ${i}`);
    expect(edits.undoDepth).toBe(3);
    expect(edits.undo()!.events).toEqual([ev(4, 'pike')]);
    expect(edits.undo()!.events).toEqual([ev(3, 'pike')]);
    expect(edits.undo()!.events).toEqual([ev(2, 'pike')]);
    expect(edits.undo()).toBeNull();
  });

  it('hands out copies: changing what it returned changes nothing inside', () => {
    const edits = loaded();
    edits.events[0].t = 9;
    edits.undo();
    expect(edits.events[0].t).toBe(0);
  });
});
