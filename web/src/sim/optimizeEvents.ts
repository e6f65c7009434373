// Several events optimized at once: their times and their presses' (x, y), by the Nelder-Mead
// simplex method (nelderMead.ts). Each evaluation simulates the take from `start` to the end of the cost window, as the
// single-event timing sweep does (optimizeTiming.ts's evaluateEvents). Times stay within `range`
// of where they were, on the step grid and in order; x and y stay in [0, 1].
import { nelderMead } from './nelderMead';
import type { MotionEvent } from '../model/motion';
import { evaluateEvents, type RunCost } from './optimizeTiming';
import { MotionPlayer } from './MotionPlayer';
import type { SimCore } from './SimCore';

export interface EventsResult {
  events: MotionEvent[];
  cost: number | null;
  previous: number | null;
  evaluations: number;
}

/** Parameter units: a time moves `range` seconds per unit, x and y half the button per unit. */
const XY_SCALE = 0.5;
/** The first simplex: each parameter moved by this many units (0.1: 30 ms, 0.05 of the button). */
const FIRST_STEP = 0.1;
/** What an invalid trial (blown up, or no cost) costs the search. */
const INVALID = 1e3;

export function optimizeEvents(
  core: SimCore,
  events: readonly MotionEvent[],
  indices: readonly number[],
  start: { step: number; bytes?: Uint8Array },
  durationSteps: number,
  cost: RunCost,
  options: { iterations?: number; range?: number; onEvaluation?(n: number, best: number | null): void } = {},
): EventsResult {
  for (const i of indices) if (!Number.isInteger(i) || i < 0 || i >= events.length) throw new RangeError(`there is no event ${i} (the motion has ${events.length})`);
  if (indices.length === 0) throw new RangeError('no events to optimize');
  const range = options.range ?? 0.3;
  const dt = core.dt;
  const player = new MotionPlayer(core);
  const base = events.map((e) => ({ ...e }));
  const trialOf = (p: number[]): { trial: MotionEvent[]; penalty: number } => {
    const trial = base.map((e) => ({ ...e }));
    let penalty = 0;
    indices.forEach((i, k) => {
      const e = trial[i], b = base[i];
      const clamp = (v: number, lo: number, hi: number) => {
        penalty += Math.max(0, lo - v, v - hi);
        return Math.min(hi, Math.max(lo, v));
      };
      if (b.t > 0) e.t = Number((Math.round(clamp(b.t + p[3 * k] * range, Math.max(dt, b.t - range), b.t + range) / dt) * dt).toFixed(6));
      e.x = Math.round(clamp(b.x + p[3 * k + 1] * XY_SCALE, 0, 1) * 1000) / 1000;
      e.y = Math.round(clamp(b.y + p[3 * k + 2] * XY_SCALE, 0, 1) * 1000) / 1000;
    });
    for (let k = 1; k < trial.length; k++) if (trial[k].t < trial[k - 1].t) penalty += 10 * (trial[k - 1].t - trial[k].t);
    return { trial, penalty };
  };
  let evaluations = 0;
  let best: { events: MotionEvent[]; cost: number | null; value: number } = { events: base, cost: null, value: Infinity };
  const previous = evaluateEvents(core, base, start, durationSteps, cost, player);
  evaluations++;
  if (previous !== null) best = { events: base, cost: previous, value: previous };
  nelderMead((p: number[]) => {
    const { trial, penalty } = trialOf(p);
    // Out of order: the events would swap, not a motion the user made.
    const ordered = trial.every((e, k) => k === 0 || e.t >= trial[k - 1].t);
    const c = ordered ? evaluateEvents(core, trial, start, durationSteps, cost, player) : null;
    evaluations++;
    const value = (c ?? INVALID) + 10 * penalty;
    if (c !== null && penalty === 0 && value < best.value) best = { events: trial, cost: c, value };
    options.onEvaluation?.(evaluations, best.cost);
    return value;
  }, new Array(3 * indices.length).fill(0), { iterations: options.iterations ?? 60, step: FIRST_STEP });
  return { events: best.events, cost: best.cost, previous, evaluations };
}
