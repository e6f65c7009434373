// Plays a motion's palette events on a SimCore with the timing rule of model/motion.ts: an event at
// time t applies at step k = round(t / dt), before the step that starts there. The state at step k
// (its frame, a snapshot taken there, its hash) is the state after the events of step k: frame 0
// shows the character already placed and posed by the t = 0 events. The online page, the CLI and
// the tests all run motions through this one class, so they agree to the bit.
import type { MotionEvent } from '../model/motion';
import { resolveAction } from '../model/palette';
import type { SimCore } from './SimCore';

export class MotionPlayer {
  private events: MotionEvent[] = [];
  /** Index of the first event not yet applied. */
  private next = 0;

  constructor(readonly core: SimCore) {}

  stepOf(t: number): number {
    return Math.round(t / this.core.dt);
  }

  /** Back to time 0 with these events; the t = 0 events are applied at once. */
  start(events: readonly MotionEvent[]): void {
    this.core.reset();
    this.events = events.map((e) => ({ ...e }));
    this.next = 0;
    this.applyDue();
  }

  /**
   * Goes on from the core's current state (a restored snapshot, or the live edge) with these
   * events: those up to the current step are taken as applied already, the rest are to come.
   */
  resume(events: readonly MotionEvent[]): void {
    this.events = events.map((e) => ({ ...e }));
    const now = this.core.stepCount;
    this.next = this.events.findIndex((e) => this.stepOf(e.t) > now);
    if (this.next < 0) this.next = this.events.length;
  }

  /**
   * Where an event at `step` goes in an event list: after the events already due at that step
   * (a press overrides what was there, not the reverse).
   */
  insertionIndex(events: readonly MotionEvent[], step: number): number {
    let at = 0;
    while (at < events.length && this.stepOf(events[at].t) <= step) at++;
    return at;
  }

  /** Adds an event at the current step (online authoring) and applies it at once. */
  press(action: string, x: number, y: number): MotionEvent {
    // Rounded for tidy files; round(t / dt) is still this step.
    const event = { t: Number((this.core.stepCount * this.core.dt).toFixed(6)), action, x, y };
    this.events.splice(this.insertionIndex(this.events, this.core.stepCount), 0, event);
    this.applyDue();
    return event;
  }

  get eventList(): readonly MotionEvent[] {
    return this.events;
  }

  private applyDue(): void {
    const now = this.core.stepCount;
    const { palette, character } = this.core.bundle;
    while (this.next < this.events.length && this.stepOf(this.events[this.next].t) <= now) {
      const e = this.events[this.next++];
      const action = palette.action(e.action);
      if (!action) throw new Error(`event ${this.next - 1}: unknown action "${e.action}"`);
      this.core.apply(resolveAction(action, e.x, e.y, character));
    }
  }

  /** Advances n steps, applying events as their steps come. Returns the simulation status. */
  advance(n: number): number {
    const core = this.core;
    const end = core.stepCount + n;
    let status = core.status;
    while (core.stepCount < end && status === 0) {
      const nextStep = this.next < this.events.length ? this.stepOf(this.events[this.next].t) : Infinity;
      const chunk = Math.min(end, Math.max(nextStep, core.stepCount + 1)) - core.stepCount;
      status = core.step(chunk);
      this.applyDue();
    }
    return status;
  }

  /** The run is over: blown up, its scene's run-end rule met (decided in the core, exact to the
   *  step whatever chunks the caller advances in), or its duration reached. */
  finished(durationSteps: number): boolean {
    const core = this.core;
    return core.blownUp || core.runEnded || core.stepCount >= durationSteps;
  }

  /** Advances toward the end of the run, at most n steps; the core stops on its own at a run end. */
  advanceRun(n: number, durationSteps: number): number {
    const core = this.core;
    if (!this.finished(durationSteps)) this.advance(Math.min(n, durationSteps - core.stepCount));
    return core.status;
  }
}
