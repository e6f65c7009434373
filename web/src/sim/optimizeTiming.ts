// Timing optimization (paper section 3.2): sample one event's time at regular points bracketing
// its current value, simulate each from the saved state at the earliest affected step to the end
// of the scene's cost window, and pick the cheapest. The evaluation is split from the planning so
// that a pool of workers (one module each) can share the samples.
import type { MotionEvent } from '../model/motion';
import { MotionPlayer } from './MotionPlayer';
import type { SimCore } from './SimCore';

export interface TimingPlan {
  eventIndex: number;
  /** The sample times, in increasing order. */
  times: number[];
  /** Samples that would move the event past a neighbour are not simulated (the order is kept). */
  valid: boolean[];
}

export interface TimingSample {
  t: number;
  /** The scene's cost, or null when the sample was not valid or never closed the cost window. */
  cost: number | null;
}

export interface TimingResult {
  eventIndex: number;
  samples: TimingSample[];
  best?: TimingSample;
  previous: TimingSample;
}

export const DEFAULT_SAMPLES = 21;
export const DEFAULT_RANGE = 0.3;

/** N regular points over [t - range, t + range], snapped to the time step. */
export function planTiming(events: readonly MotionEvent[], eventIndex: number, dt: number, range = DEFAULT_RANGE, samples = DEFAULT_SAMPLES): TimingPlan {
  if (!Number.isInteger(eventIndex) || eventIndex < 0 || eventIndex >= events.length)
    throw new RangeError(`there is no event ${eventIndex} (the motion has ${events.length})`);
  if (!(range > 0) || range > 5) throw new RangeError(`the range must be in (0, 5] s, got ${range}`);
  if (!Number.isInteger(samples) || samples < 2 || samples > 201) throw new RangeError(`samples must be a whole number in [2, 201], got ${samples}`);
  const t0 = events[eventIndex].t;
  const lo = eventIndex > 0 ? events[eventIndex - 1].t : 0;
  const hi = eventIndex + 1 < events.length ? events[eventIndex + 1].t : Infinity;
  const times: number[] = [];
  const valid: boolean[] = [];
  for (let i = 0; i < samples; i++) {
    const raw = t0 - range + (2 * range * i) / (samples - 1);
    const t = Math.round(raw / dt) * dt;
    times.push(Number(t.toFixed(9)));
    valid.push(t >= lo && t <= hi && t >= 0);
  }
  // The current timing is always among the samples, so the best can never be worse than it.
  if (!times.includes(t0)) {
    const at = times.findIndex((t) => t > t0);
    times.splice(at < 0 ? times.length : at, 0, t0);
    valid.splice(at < 0 ? valid.length : at, 0, true);
  }
  return { eventIndex, times, valid };
}

/** The earliest step any sample (or the current timing) changes: the samples start from a state before it. */
export function firstAffectedStep(plan: TimingPlan, events: readonly MotionEvent[], dt: number): number {
  const ts = [events[plan.eventIndex].t, ...plan.times.filter((_, i) => plan.valid[i])];
  return Math.round(Math.min(...ts) / dt);
}

/** The cost of the run on `core` so far, or null while it is not known yet (a sport's timingCost). */
export type RunCost = (core: SimCore) => number | null;

/**
 * Simulates the chosen samples on `core`, each from `start` (a snapshot at `start.step`, which must
 * come before the first affected step; time 0 when start.step is 0) to the end of the cost window
 * or of the run.
 */
export function evaluateTiming(
  core: SimCore,
  events: readonly MotionEvent[],
  eventIndex: number,
  times: readonly number[],
  start: { step: number; bytes?: Uint8Array },
  durationSteps: number,
  cost: RunCost,
): (number | null)[] {
  const player = new MotionPlayer(core);
  return times.map((t) => evaluateEvents(core, events.map((e, i) => (i === eventIndex ? { ...e, t } : e)), start, durationSteps, cost, player));
}

/** The cost of one set of events, simulated on `core` from `start` (as evaluateTiming's samples). */
export function evaluateEvents(
  core: SimCore,
  events: readonly MotionEvent[],
  start: { step: number; bytes?: Uint8Array },
  durationSteps: number,
  cost: RunCost,
  player = new MotionPlayer(core),
): number | null {
  if (start.step > 0 && start.bytes) {
    core.loadSnapshot(start.bytes);
    player.resume(events);
  } else player.start(events);
  let value = cost(core);
  while (value === null && !core.blownUp && core.stepCount < durationSteps) {
    player.advance(Math.min(25, durationSteps - core.stepCount));
    value = cost(core);
  }
  return core.blownUp ? null : value;
}

export function pickBest(plan: TimingPlan, costs: readonly (number | null)[], current: number): TimingResult {
  const samples = plan.times.map((t, i) => ({ t, cost: plan.valid[i] ? costs[i] : null }));
  let best: TimingSample | undefined;
  for (const s of samples) {
    if (s.cost === null) continue;
    if (!best || s.cost < best.cost! || (s.cost === best.cost && Math.abs(s.t - current) < Math.abs(best.t - current))) best = s;
  }
  const previous = samples.find((s) => s.t === current)!;
  return { eventIndex: plan.eventIndex, samples, best, previous };
}
