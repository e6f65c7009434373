// The one owner of a take's events, their revisions and the undo history (paper section 3.2:
// every change of the events is one undoable edit). DOM-free, so every kind of edit is tested in
// Node (tests/takeEdits.test.ts).
//
// Two kinds of edit:
//   - change: the page knows the new events (a drag, a nudge, a parameter change, a delete, clear,
//     a retiming run's result, an optimization): they become current at once;
//   - request: the worker computes them (a palette press, live or paused, lands where the
//     simulation is): the history entry is made at once, the events arrive with `accept`.
// Every edit gets a new revision; the worker echoes it, so an answer to an older revision (a newer
// edit is on its way) is ignored. A refused edit is withdrawn: its history entry goes and the
// events are what they were before it, so the page shows what the worker holds.
import type { MotionEvent } from '../model/motion';

export interface HistoryEntry {
  events: MotionEvent[];
  label: string;
}

export interface Revision {
  rev: number;
  events: MotionEvent[];
  label: string;
}

export const copyEvents = (events: readonly MotionEvent[]): MotionEvent[] => events.map((e) => ({ t: e.t, action: e.action, x: e.x, y: e.y }));

export class TakeEdits {
  private current: MotionEvent[] = [];
  private rev = 0;
  private undoStack: HistoryEntry[] = [];
  private redoStack: HistoryEntry[] = [];
  /** The revision whose entry tops the undo stack, while the worker may still refuse it. */
  private open: { rev: number; before: MotionEvent[] } | null = null;

  constructor(readonly maxDepth = 200) {}

  /** The take's events (a copy). */
  get events(): MotionEvent[] {
    return copyEvents(this.current);
  }
  /** The take's events without a copy: the page's one list, which views read. It is never changed
   *  in place (every edit makes a new array), so a reference kept across an edit is the list before it. */
  get list(): readonly MotionEvent[] {
    return this.current;
  }
  get revision(): number {
    return this.rev;
  }
  get undoDepth(): number {
    return this.undoStack.length;
  }
  get redoDepth(): number {
    return this.redoStack.length;
  }
  get undoLabel(): string | undefined {
    return this.undoStack.at(-1)?.label;
  }
  get redoLabel(): string | undefined {
    return this.redoStack.at(-1)?.label;
  }

  /** A new take (loaded, opened, restored): its events, an empty history; the revision stays (the load had its own, from bump()). */
  load(events: readonly MotionEvent[]): void {
    this.current = copyEvents(events);
    this.undoStack = [];
    this.redoStack = [];
    this.open = null;
  }

  /** A new revision that changes no events (a load; a retiming run, whose live presses share it). */
  bump(): number {
    this.open = null;
    return ++this.rev;
  }

  /** An edit whose result is known: one history entry, the events current at once. */
  change(events: readonly MotionEvent[], label: string): Revision {
    this.record(label);
    this.current = copyEvents(events);
    return { rev: this.rev, events: this.events, label };
  }

  /** An edit the worker computes (a press): one history entry now, the events with accept(). */
  request(label: string): number {
    this.record(label);
    return this.rev;
  }

  /** The worker's events for a revision; false (and nothing changes) for an older one. */
  accept(rev: number, events: readonly MotionEvent[]): boolean {
    if (rev !== this.rev) return false;
    this.current = copyEvents(events);
    return true;
  }

  /** The worker refused the revision: its entry is withdrawn and the events are as before it. */
  refuse(rev: number): boolean {
    if (!this.open || this.open.rev !== rev) return false;
    this.undoStack.pop();
    this.current = this.open.before;
    this.open = null;
    return true;
  }

  undo(): Revision | null {
    const e = this.undoStack.pop();
    if (!e) return null;
    this.redoStack.push({ events: copyEvents(this.current), label: e.label });
    this.current = copyEvents(e.events);
    this.open = null;
    return { rev: ++this.rev, events: this.events, label: e.label };
  }

  redo(): Revision | null {
    const e = this.redoStack.pop();
    if (!e) return null;
    this.undoStack.push({ events: copyEvents(this.current), label: e.label });
    this.current = copyEvents(e.events);
    this.open = null;
    return { rev: ++this.rev, events: this.events, label: e.label };
  }

  private record(label: string): void {
    const before = copyEvents(this.current);
    this.undoStack.push({ events: before, label });
    if (this.undoStack.length > this.maxDepth) this.undoStack.shift();
    this.redoStack = [];
    this.open = { rev: ++this.rev, before };
  }
}
