// "Find me a …": a random local search over a take's palette presses (their times and x, y) until
// the sport's judge calls the run the named stunt (FindTarget.score below 1), within a time budget.
// It moves presses only, so what it finds is a motion a user could have pressed, and a normal,
// editable take. The CLI's `airtime find` and the page's worker pool run it alike.
import type { ModelIndex, ModelReader, SceneBundle } from '../model/bundle';
import { parseMotion, type Motion, type MotionEvent } from '../model/motion';
import { runMotion } from '../sim/runMotion';
import type { SimCore } from '../sim/SimCore';
import { judgeRun } from '.';
import { perturbPresses } from './pressSearch';
import type { FindTarget, Verdict } from './sport';

/** A scene's presets with their codes: the starts a FindTarget chooses from (its seed). */
export function scenePresets(reader: ModelReader, index: ModelIndex, sceneId: string): Promise<{ code?: string; motion: Motion }[]> {
  return Promise.all(index.motions.filter((m) => m.scene === sceneId).map(async (m) => ({ code: m.code, motion: parseMotion(m.file, await reader(m.file)) })));
}

export interface FindProgress {
  evaluations: number;
  seconds: number;
  value: number;
  verdict: Verdict | null;
}

export interface FindResult extends FindProgress {
  found: boolean;
  motion: Motion;
}

export interface FindOptions {
  /** Seconds of search at most. */
  budget: number;
  /** Seeds the search's generator (the same seed, the same search). */
  seed?: number;
  /** Seconds a press may move from where the start has it. */
  spread?: number;
  /** Called each time the search improves on its best. */
  onBest?(p: FindProgress, motion: Motion): void;
  /** Polled between runs: true stops the search (it returns its best). */
  stop?(): boolean;
  now?(): number;
}

/** Searches from the nearest of `starts` (each judged once first; the CLI's and the page's "from
 *  this take" give one, a find target's seed may give several). */
export function findStunt(core: SimCore, bundle: SceneBundle, target: FindTarget, starts: readonly Motion[], options: FindOptions): FindResult {
  if (starts.length === 0) throw new Error('the search needs a motion to start from');
  const now = options.now ?? (() => performance.now());
  const t0 = now();
  const spread = options.spread ?? 0.3;
  let seed = (options.seed ?? 1) >>> 0 || 1;
  const random = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  const dt = core.dt;
  const onStep = (t: number) => Number((Math.round(t / dt) * dt).toFixed(6));
  const evaluate = (motion: Motion, events: MotionEvent[]) => {
    const result = runMotion(core, { ...motion, events }, { trajectory: true, source: 'the search' });
    const verdict = judgeRun(bundle, result);
    return { value: target.score(verdict), verdict };
  };
  const pressesOf = (m: Motion) => m.events.map((e) => ({ t: e.t, action: e.action, x: e.x, y: e.y }));
  let start = starts[0];
  let best = pressesOf(start);
  let { value, verdict } = evaluate(start, best);
  let evaluations = 1;
  for (const other of starts.slice(1)) {
    const presses = pressesOf(other);
    const s = evaluate(other, presses);
    evaluations++;
    if (s.value < value) [start, best, { value, verdict }] = [other, presses, s];
  }
  const base = best;
  const range = (k: number, key: 't' | 'x' | 'y'): [number, number] | null =>
    key === 't' ? (base[k].t === 0 ? null : [Math.max(0.02, base[k].t - spread), base[k].t + spread]) : [0, 1];
  const progress = (): FindProgress => ({ evaluations, seconds: (now() - t0) / 1000, value, verdict });
  options.onBest?.(progress(), { ...start, events: best });
  let scale = 1;
  while (value >= 1 && (now() - t0) / 1000 < options.budget && !options.stop?.()) {
    if (evaluations % 100 === 99) scale *= 0.6;
    const trial = perturbPresses(best, scale, { range, keep: 0.5, random, onStep });
    const s = evaluate(start, trial);
    evaluations++;
    if (s.value < value) {
      best = trial;
      ({ value, verdict } = s);
      options.onBest?.(progress(), { ...start, events: best });
    }
  }
  return { ...progress(), found: value < 1, motion: { ...start, events: best } };
}
