// One retiming run (paper section 3.2): the take replays from t = 0 and each Space press gives the
// next event, in the original order, the take time on screen at the key's own instant. The worker
// computes where a press lands (it answers with the take's events), so one press is in flight at a
// time; presses made meanwhile wait in order, each with its own step, and go out one by one as
// the answers come, so none is dropped. The t = 0 events (start position, stance) keep their time.
// DOM-free (tests/modes.test.ts).
import type { MotionEvent } from '../model/motion';
import { copyEvents } from './TakeEdits';

/** A Space press of a run: the event it places and the step it was made at. */
export interface RetimePress {
  event: MotionEvent;
  step: number;
}

export class RetimeRun {
  /** How many events keep their time (those at step 0). */
  readonly fixed: number;
  /** The events to retime, in their original order. */
  readonly queue: readonly MotionEvent[];
  /** How many have been given a new time. */
  private nextIndex = 0;
  /** A press is on its way to the worker. */
  private waiting = false;
  /** Presses made while one was in flight, in order, each with the step it was made at. */
  private readonly backlog: RetimePress[] = [];
  /** The run ended or all events were pressed: commit once the last press came back. */
  private ending = false;
  /** The step the last press was given (0 before the first: the fixed events sit there). */
  private lastStep = 0;
  /** The events as the worker holds them: the fixed ones, then those retimed so far. */
  private retimed: MotionEvent[];
  /** What the timeline shows: the retimed events, then the rest at their old times. */
  private shown: MotionEvent[];

  private constructor(events: readonly MotionEvent[], dt: number) {
    this.fixed = events.filter((e) => Math.round(e.t / dt) === 0).length;
    this.queue = copyEvents(events.slice(this.fixed));
    this.retimed = copyEvents(events.slice(0, this.fixed));
    this.shown = this.view();
  }

  /** A run over `events`, or null when nothing comes after t = 0. */
  static start(events: readonly MotionEvent[], dt: number): RetimeRun | null {
    const run = new RetimeRun(events, dt);
    return run.queue.length ? run : null;
  }

  /** The events the replay starts with (the fixed ones). */
  get startEvents(): MotionEvent[] {
    return copyEvents(this.retimed.slice(0, this.fixed));
  }
  /** The event the next Space press places (undefined when all are placed). */
  get nextEvent(): MotionEvent | undefined {
    return this.queue[this.nextIndex];
  }
  get placed(): number {
    return this.nextIndex;
  }
  /** The timeline's events during the run (updated when a press comes back). */
  get events(): readonly MotionEvent[] {
    return this.shown;
  }
  /** Every event has been pressed or the run ended: commit once nothing is in flight. */
  get complete(): boolean {
    return this.ending || this.nextIndex >= this.queue.length;
  }

  /**
   * Space at `step`: the press to send now, or null (queued behind the one in flight, or none left).
   * Two presses are two instants, so each lands at least one step after the one before (and after
   * t = 0), even when the clock on screen stood still between them (a stalled frame, a jump).
   */
  press(step: number): RetimePress | null {
    if (this.ending || this.nextIndex >= this.queue.length) return null;
    step = Math.max(step, this.lastStep + 1);
    this.lastStep = step;
    const p = { event: this.queue[this.nextIndex++], step };
    if (this.nextIndex >= this.queue.length) this.ending = true;
    if (this.waiting) {
      this.backlog.push(p);
      return null;
    }
    this.waiting = true;
    return p;
  }

  /** The worker's events after a press; the next queued press, to send now (null: none waits). */
  pressed(events: readonly MotionEvent[]): RetimePress | null {
    this.retimed = copyEvents(events);
    this.shown = this.view();
    const next = this.backlog.shift() ?? null;
    this.waiting = next !== null;
    return next;
  }

  /** The worker refused the press: the ones queued behind it go too. */
  refused(): void {
    this.waiting = false;
    this.backlog.length = 0;
  }

  /** The replay reached its end: true when the run can be committed now, false once its press is back. */
  end(): boolean {
    if (this.waiting) {
      this.ending = true;
      return false;
    }
    return true;
  }

  /**
   * The retimed take: the events retimed, then those the run ended before, kept after the last
   * retimed one (the order never changes).
   */
  result(): { events: MotionEvent[]; done: number; rest: number } {
    const done = this.retimed.length - this.fixed;
    let last = this.retimed.length ? this.retimed[this.retimed.length - 1].t : 0;
    const rest = this.queue.slice(done).map((e) => {
      last = Math.max(last, e.t);
      return { ...e, t: last };
    });
    return { events: [...copyEvents(this.retimed), ...rest], done, rest: rest.length };
  }

  private view(): MotionEvent[] {
    return [...this.retimed, ...this.queue.slice(this.nextIndex)].sort((a, b) => a.t - b.t);
  }
}
