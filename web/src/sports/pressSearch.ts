// One trial of the preset-authoring searches (sports/*/author.ts): the best presses so far, each
// time and (x, y) moved with some chance, mostly by a local step that shrinks with `scale` and now
// and then to anywhere in its range; times land on simulation steps and stay in order.
import type { MotionEvent } from '../model/motion';

export interface PressSearch {
  /** The range a press's value may take, or null to keep it. */
  range(index: number, key: 't' | 'x' | 'y'): [number, number] | null;
  /** The chance a value is left as it is in a trial. */
  keep: number;
  /** Uniform in [0, 1): the search's seeded generator. */
  random(): number;
  /** A time on the simulation's step grid. */
  onStep(t: number): number;
}

export function perturbPresses(best: readonly MotionEvent[], scale: number, s: PressSearch): MotionEvent[] {
  const trial = best.map((e, k) => {
    const out = { ...e };
    for (const key of ['t', 'x', 'y'] as const) {
      const r = s.range(k, key);
      if (!r || s.random() < s.keep) continue;
      const v = s.random() < 0.08 ? r[0] + s.random() * (r[1] - r[0]) : out[key] + (s.random() - 0.5) * (r[1] - r[0]) * 0.5 * scale;
      const clamped = Math.min(r[1], Math.max(r[0], v));
      out[key] = key === 't' ? s.onStep(clamped) : Math.round(clamped * 1000) / 1000;
    }
    return out;
  });
  for (let k = 1; k < trial.length; k++) if (trial[k].t <= trial[k - 1].t) trial[k].t = s.onStep(trial[k - 1].t + 0.02);
  return trial;
}
