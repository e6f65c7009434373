// Plays a motion's palette events on a SimCore with the timing rule of model/motion.ts: an event at
// time t applies at step k = round(t / dt), before the step that starts there. The state at step k
// (its frame, a snapshot taken there, its hash) is the state after the events of step k: frame 0
// shows the character already placed and posed by the t = 0 events. The online page, the CLI and
// the tests all run motions through this one class, so they agree to the bit.
//
// Beside the events, a control track (model/controlTrack.ts: a gamepad's sticks, per step) is played
// the same way: a change at step k is set on the core's channels after that step's events.
import type { MotionEvent } from '../model/motion';
import { resolveAction } from '../model/palette';
import { SIM_MAX_CHANNELS } from './abi';
import { CONTROL_SCALE, ControlTrack, quantizeControl } from '../model/controlTrack';
import type { SimCore } from './SimCore';

export class MotionPlayer {
  private events: MotionEvent[] = [];
  /** Index of the first event not yet applied. */
  private next = 0;
  private track = new ControlTrack();
  /** Index of the first control change not yet applied. */
  private nextControl = 0;
  /** Each channel's value in force (q, the track's integers). */
  private readonly current = new Int16Array(SIM_MAX_CHANNELS);
  /** Scratch for the core: NaN keeps a channel. */
  private readonly channelValues = new Float64Array(SIM_MAX_CHANNELS);

  constructor(readonly core: SimCore) {}

  /** The control track to play (kept across start, resume and rewinds until replaced). */
  setControls(track: ControlTrack): void {
    this.track = track;
    this.nextControl = this.track.firstAfter(this.core.stepCount);
  }

  get controls(): ControlTrack {
    return this.track;
  }

  stepOf(t: number): number {
    return Math.round(t / this.core.dt);
  }

  /** Back to time 0 with these events; the t = 0 events are applied at once. */
  start(events: readonly MotionEvent[]): void {
    this.core.reset();
    this.events = events.map((e) => ({ ...e }));
    this.next = 0;
    this.nextControl = 0;
    this.current.fill(0);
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
    this.nextControl = this.track.firstAfter(now);
    this.track.valuesAt(now, this.current);
  }

  /**
   * Live driving: the channels' values (stick positions in [-1, 1], by the palette's channel order)
   * from the current step on. Later changes are dropped (the take goes on live from here); only
   * channels whose quantized value changed are recorded, and they apply before the next step.
   */
  drive(values: ArrayLike<number>): void {
    const now = this.core.stepCount;
    this.track.truncateAfter(now);
    const n = Math.min(values.length, this.core.bundle.palette.channels.length);
    this.channelValues.fill(NaN);
    let changed = false;
    for (let c = 0; c < n; c++) {
      const q = quantizeControl(values[c]);
      if (q === this.current[c]) continue;
      this.track.push(now, c, q);
      this.current[c] = q;
      this.channelValues[c] = q / CONTROL_SCALE;
      changed = true;
    }
    this.nextControl = this.track.length;
    if (changed) this.core.setChannels(this.channelValues);
  }

  /** The current value of channel c, as applied (q / CONTROL_SCALE). */
  channelValue(c: number): number {
    return this.current[c] / CONTROL_SCALE;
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
    const track = this.track;
    if (this.nextControl >= track.length || track.step(this.nextControl) > now) return;
    this.channelValues.fill(NaN);
    while (this.nextControl < track.length && track.step(this.nextControl) <= now) {
      const i = this.nextControl++;
      const c = track.channel(i), q = track.value(i);
      this.current[c] = q;
      this.channelValues[c] = q / CONTROL_SCALE;
    }
    this.core.setChannels(this.channelValues);
  }

  /** Advances n steps, applying events as their steps come. Returns the simulation status. */
  advance(n: number): number {
    const core = this.core;
    const end = core.stepCount + n;
    let status = core.status;
    while (core.stepCount < end && status === 0) {
      const nextEvent = this.next < this.events.length ? this.stepOf(this.events[this.next].t) : Infinity;
      const nextStep = Math.min(nextEvent, this.nextControl < this.track.length ? this.track.step(this.nextControl) : Infinity);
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
