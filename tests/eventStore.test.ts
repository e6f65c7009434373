// The page keeps one event list, in TakeEdits: what the timeline shows is `list`, never a copy
// that could drift from the take. It is replaced, never changed in place, so a reference taken
// before an edit is the take before it (the app compares the two when the worker answers).
import { describe, expect, it } from 'vitest';
import type { MotionEvent } from '../web/src/model/motion';
import { TakeEdits } from '../web/src/app/TakeEdits';

const ev = (t: number, action: string, x = 0.5, y = 0.5): MotionEvent => ({ t, action, x, y });
const START = [ev(0, 'stand-forward'), ev(0.5, 'crouch-forward'), ev(1.5, 'takeoff-forward')];

function loaded(): TakeEdits {
  const edits = new TakeEdits();
  edits.bump();
  edits.load(START);
  return edits;
}

describe('the one event list', () => {
  it('follows every edit, undo and redo', () => {
    const edits = loaded();
    expect(edits.list).toEqual(START);
    edits.change(START.slice(0, 2), 'delete');
    expect(edits.list).toEqual(START.slice(0, 2));
    edits.undo();
    expect(edits.list).toEqual(START);
    edits.redo();
    expect(edits.list).toEqual(START.slice(0, 2));
  });

  it('a reference kept across an edit still holds the events before it', () => {
    const edits = loaded();
    const before = edits.list;
    const rev = edits.request('record');
    edits.accept(rev, [...START, ev(1.8, 'pike')]);
    expect(before).toEqual(START);
    expect(edits.list).toHaveLength(4);
    expect(edits.list).not.toBe(before);
  });

  it('changing what an edit was given does not reach the take', () => {
    const edits = loaded();
    const mine = [ev(0, 'stand-forward'), ev(0.7, 'tuck')];
    edits.change(mine, 'move');
    mine[1].t = 3;
    mine.push(ev(4, 'pike'));
    expect(edits.list).toEqual([ev(0, 'stand-forward'), ev(0.7, 'tuck')]);
    // Nor does changing the copy `events` hands out.
    edits.events[0].x = 0.1;
    expect(edits.list[0].x).toBe(0.5);
  });

  it('undo after an edit restores the previous events, and the label says what was undone', () => {
    const edits = loaded();
    edits.change([START[0], ev(0.45, 'crouch-forward'), START[2]], 'move “crouch forward” to 0.450 s');
    expect(edits.undoLabel).toBe('move “crouch forward” to 0.450 s');
    const u = edits.undo()!;
    expect(u.label).toBe('move “crouch forward” to 0.450 s');
    expect(edits.list).toEqual(START);
    expect(edits.redoLabel).toBe('move “crouch forward” to 0.450 s');
  });

  it('keeps at most maxDepth edits: the oldest goes first', () => {
    const edits = new TakeEdits(3);
    edits.load([]);
    for (let k = 1; k <= 5; k++) edits.change(Array.from({ length: k }, (_, i) => ev(i, 'pike')), `add ${k}`);
    expect(edits.undoDepth).toBe(3);
    edits.undo();
    edits.undo();
    edits.undo();
    expect(edits.undo()).toBeNull();
    expect(edits.list).toHaveLength(2); // the state after edit 2: edits 1 and 2 fell off the history
  });
});
