// Optimize mode (paper section 3.2): samples the selected event's time on the worker pool, draws
// each sample's cost on the timeline as it comes, then moves the event to the cheapest sample as one
// undoable edit (the take before becomes the ghost). Started and ended through Modes, so it never
// overlaps a retiming run; a change of the take while it runs discards the result.
import type { MotionEvent } from '../model/motion';
import { DEFAULT_RANGE, DEFAULT_SAMPLES, firstAffectedStep, pickBest, planTiming } from '../sim/optimizeTiming';
import type { Timeline } from '../ui/Timeline';
import type { Modes } from './Modes';
import { CancelledError, type OptimizerPool } from './OptimizerPool';
import type { PageView } from './PageView';
import { errText } from './Persistence';
import type { SimClient } from './SimClient';
import { copyEvents } from './TakeEdits';

/** What the optimizer needs of the app. */
export interface OptimizeHost {
  readonly dt: number;
  readonly durationSteps: number;
  readonly sceneId: string;
  readonly modelsBase: string;
  /** The take's events and the selected one. */
  readonly events: readonly MotionEvent[];
  readonly selected: number;
  /** The take is driven by recorded sticks (a gamepad ride): the optimizer's sample runs replay
   *  palette events only, so it has no timing optimization. */
  readonly driven: boolean;
  /** The take's revision (it changes with every edit). */
  revision(): number;
  label(e: MotionEvent): string;
  say(text: string): void;
  showError(message: string): void;
  /** Mode entered: stop playing, update the buttons. */
  began(): void;
  /** Mode left: update the buttons. */
  ended(): void;
  /** The optimized take: one edit, with the ghost, then played from the start. */
  commit(events: MotionEvent[], label: string, index: number): void;
}

export class TimingOptimizer {
  constructor(
    private readonly host: OptimizeHost,
    private readonly modes: Modes,
    private readonly pool: OptimizerPool,
    private readonly client: SimClient,
    private readonly timeline: Timeline,
    private readonly view: PageView,
  ) {
    view.el.optSamples.value = String(DEFAULT_SAMPLES);
    view.el.optRange.value = String(DEFAULT_RANGE);
  }

  cancel(): void {
    this.pool.cancel();
  }

  /** A gamepad ride is refused, with the reason said. */
  private refusedDriven(): boolean {
    if (this.host.driven) this.host.say('A gamepad ride has no timing optimization: its run is its recorded sticks, which the sample runs do not replay.');
    return this.host.driven;
  }

  /** Into optimize mode, the progress row shown at `progress`, the result line saying `intro`. */
  private begin(progress: string, intro: string): void {
    const el = this.view.el;
    this.modes.startOptimize();
    this.host.began();
    el.optProgressRow.hidden = false;
    el.optProgress.value = 0;
    el.optProgressText.textContent = progress;
    el.optResult.classList.remove('muted');
    el.optResult.textContent = intro;
  }

  private end(): void {
    this.modes.finish('optimize');
    this.view.el.optProgressRow.hidden = true;
    this.host.ended();
  }

  /** Optimizes the selected event's time (the caller checked the simulation is usable). */
  async run(): Promise<void> {
    const host = this.host;
    const el = this.view.el;
    if (!this.modes.can('optimize')) return;
    const i = host.selected;
    const e = host.events[i];
    if (this.refusedDriven()) return;
    if (!e) {
      host.say('Select the event to optimize on the timeline first.');
      el.optResult.textContent = 'Select an event on the timeline, then optimize its time.';
      return;
    }
    const samples = Number(el.optSamples.value);
    const range = Number(el.optRange.value);
    let plan;
    try {
      plan = planTiming(host.events, i, host.dt, range, samples);
    } catch (err) {
      host.showError(`Optimize timing: ${errText(err)}`);
      return;
    }
    const events = copyEvents(host.events);
    const rev = host.revision();
    const total = plan.valid.filter(Boolean).length;
    this.begin(`0 / ${total}`, `Sampling ${host.label(e)} at ${plan.times.length} times in ${e.t.toFixed(3)} ± ${range} s on ${Math.min(this.pool.size, total)} worker${this.pool.size === 1 ? '' : 's'}…`);
    const curve = plan.times.map((t) => ({ t, cost: null as number | null }));
    this.timeline.setCurve(curve, undefined, i);
    const t0 = performance.now();
    try {
      const start = await this.client.stateBefore(firstAffectedStep(plan, events, host.dt));
      const costs = await this.pool.run(
        {
          sceneId: host.sceneId, modelsBase: host.modelsBase, events, eventIndex: i, start,
          durationSteps: host.durationSteps, times: plan.times.map((t, k) => (plan.valid[k] ? t : null)),
        },
        (done, n, k, cost) => {
          el.optProgress.value = done / n;
          el.optProgressText.textContent = `${done} / ${n}`;
          curve[k].cost = cost;
          this.timeline.setCurve(curve, undefined, i);
        },
      );
      const wall = (performance.now() - t0) / 1000;
      if (host.revision() !== rev) {
        el.optResult.textContent = 'The take changed while optimizing: the result was discarded.';
        this.timeline.setCurve(null);
        return;
      }
      const result = pickBest(plan, costs, e.t);
      this.timeline.setCurve(result.samples, result.best?.t, i);
      const prevCost = result.previous.cost;
      if (!result.best) {
        el.optResult.textContent = `No sample reached the water (${wall.toFixed(2)} s): try a wider range.`;
        return;
      }
      const fmt = (c: number | null) => (c === null ? 'none' : c.toFixed(4));
      if (result.best.t === e.t) {
        el.optResult.textContent = `${host.label(e)} is already at its best time, ${e.t.toFixed(3)} s (cost ${fmt(prevCost)}). ${total} samples in ${wall.toFixed(2)} s.`;
        host.say('Optimization done: the current timing is the best sampled.');
        return;
      }
      const moved = copyEvents(events);
      moved[i] = { ...e, t: result.best.t };
      host.commit(moved, `optimize ${host.label(e)}’s time`, i);
      el.optResult.textContent =
        `Moved ${host.label(e)} ${e.t.toFixed(3)} → ${result.best.t.toFixed(3)} s: cost ${fmt(prevCost)} → ${fmt(result.best.cost)}. ` +
        `${total} samples in ${wall.toFixed(2)} s. The ghost shows the take before.`;
      host.say('Optimization done: the event moved to the cheapest sample (undo restores it).');
    } catch (err) {
      if (err instanceof CancelledError) {
        el.optResult.textContent = 'Optimization cancelled; the take is unchanged.';
        this.timeline.setCurve(null);
      } else host.showError(`Optimize timing: ${errText(err)}`);
    } finally {
      this.end();
    }
  }

  /**
   * Optimizes every event after t = 0 at once, times and (x, y), by the simplex method on a pool
   * worker (sim/optimizeEvents.ts), from the saved state before the first of them.
   */
  async runAll(): Promise<void> {
    const host = this.host, el = this.view.el;
    if (!this.modes.can('optimize')) return;
    if (this.refusedDriven()) return;
    const events = copyEvents(host.events);
    const indices = events.flatMap((e, i) => (e.t > 0 ? [i] : []));
    if (indices.length === 0) {
      host.say('Nothing to optimize: press events after t = 0 first.');
      return;
    }
    const range = Number(el.optRange.value) || DEFAULT_RANGE;
    const iterations = ALL_ITERATIONS;
    const rev = host.revision();
    this.begin('0 runs', `Optimizing ${indices.length} events' times and x, y together (simplex method, ± ${range} s)…`);
    const t0 = performance.now();
    try {
      const first = Math.round(Math.max(0, Math.min(...indices.map((i) => events[i].t)) - range) / host.dt);
      const start = await this.client.stateBefore(first);
      const r = await this.pool.optimizeEvents(
        { sceneId: host.sceneId, modelsBase: host.modelsBase, events, indices, startStep: start.step, bytes: start.bytes, durationSteps: host.durationSteps, iterations, range },
        (n, best) => {
          el.optProgress.value = Math.min(1, n / (2 * iterations));
          el.optProgressText.textContent = `${n} runs, best ${best === null ? '—' : best.toFixed(4)}`;
        },
      );
      const wall = (performance.now() - t0) / 1000;
      const fmt = (c: number | null) => (c === null ? 'none' : c.toFixed(4));
      if (host.revision() !== rev) {
        el.optResult.textContent = 'The take changed while optimizing: the result was discarded.';
        return;
      }
      if (r.cost === null || (r.previous !== null && r.cost >= r.previous)) {
        el.optResult.textContent = `No better take found (cost ${fmt(r.previous)}; ${r.evaluations} runs in ${wall.toFixed(1)} s).`;
        return;
      }
      host.commit(r.events, `optimize ${indices.length} events`, indices[0]);
      el.optResult.textContent = `Moved ${indices.length} events together: cost ${fmt(r.previous)} → ${fmt(r.cost)}, ${r.evaluations} runs in ${wall.toFixed(1)} s. The ghost shows the take before.`;
      host.say('Optimization done (undo restores the take before).');
    } catch (err) {
      if (err instanceof CancelledError) el.optResult.textContent = 'Optimization cancelled; the take is unchanged.';
      else host.showError(`Optimize: ${errText(err)}`);
    } finally {
      this.end();
    }
  }
}

/** The simplex method's iterations for "Optimize all" (about two runs each). */
const ALL_ITERATIONS = 40;
