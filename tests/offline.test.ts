// Offline authoring on the core: resimulation from saved states equals a run from zero, the
// timing optimizer never makes a motion worse, and share links carry a motion exactly.
import { describe, expect, it } from 'vitest';
import { motionFromLink, motionToLink } from '../web/src/model/link';
import { ModelError } from '../web/src/model/check';
import { durationSteps, runMotion } from '../web/src/sim/runMotion';
import { evaluateTiming, pickBest, planTiming } from '../web/src/sim/optimizeTiming';
import { Take } from '../web/src/sim/Take';
import { loadMotion, newCore, PRESET_DIVE } from './helpers';
import { judgeTake, timingCostOf } from '../web/src/sports';

describe('resimulation from saved states', () => {
  it('gives after an edit exactly what a run from zero gives, and resumes late', async () => {
    const motion = loadMotion(PRESET_DIVE);
    const core = await newCore();
    const take = new Take(core, durationSteps(core, motion));
    const first = take.simulate(motion.events);
    expect(first.resumedFrom).toBe(0);
    expect(first.stateHash).toBe(runMotion(await newCore(), motion).stateHash);

    // Move the pike later and change the extension's parameters.
    const edited = structuredClone(motion.events);
    edited[3].t += 0.04;
    edited[4].x = 0.3;
    const again = take.simulate(edited);
    expect(again.resumedFrom).toBeGreaterThan(0);
    expect(again.resumedFrom).toBeLessThanOrEqual(Math.round(edited[3].t / core.dt) - Math.round(0.04 / core.dt));
    const fromZero = runMotion(await newCore(), { ...motion, events: edited });
    expect(again.stateHash).toBe(fromZero.stateHash);
    expect(again.steps).toBe(fromZero.steps);
    expect(again.stateHash).not.toBe(first.stateHash);

    // Undo: back to the original events, again from a saved state, again the original bits.
    expect(take.simulate(motion.events).stateHash).toBe(first.stateHash);
  });

  it('keeps a frame per step for scrubbing', async () => {
    const motion = loadMotion(PRESET_DIVE);
    const core = await newCore();
    const take = new Take(core, durationSteps(core, motion));
    const r = take.simulate(motion.events);
    expect(take.length).toBe(r.steps);
    const start = Array.from(take.frame(0));
    const end = Array.from(take.frame(r.steps));
    expect(start[1]).toBeGreaterThan(5); // pelvis above the platform
    expect(end[1]).toBeLessThan(0); // and under water at the end
  });
});

describe('live takes', () => {
  it('record presses at the current step and replay them to the same bits', async () => {
    const motion = loadMotion(PRESET_DIVE);
    const core = await newCore();
    const take = new Take(core, durationSteps(core, motion));
    take.rewind([], true);
    // Press each preset event at its step while stepping in uneven chunks, as a page would.
    let next = 0;
    const chunks = [7, 33, 1, 60, 16];
    for (let i = 0; !take.finished; i++) {
      while (next < motion.events.length && Math.round(motion.events[next].t / core.dt) === core.stepCount) {
        const e = motion.events[next++];
        take.press(e.action, e.x, e.y);
      }
      const due = next < motion.events.length ? Math.round(motion.events[next].t / core.dt) - core.stepCount : Infinity;
      take.advance(Math.min(chunks[i % chunks.length], due));
    }
    expect(take.eventList.map((e) => e.action)).toEqual(motion.events.map((e) => e.action));
    expect(take.last!.stateHash).toBe(runMotion(await newCore(), motion).stateHash);
    expect(judgeTake(take)!.code).toBe('101B');
  });
});

describe('timing optimization', () => {
  it('samples 21 points over +-0.3 s, never worsens the cost and picks the minimum', async () => {
    const motion = loadMotion(PRESET_DIVE);
    const core = await newCore();
    // Start from a worse timing of the last event, as a user might.
    const events = structuredClone(motion.events);
    const last = events.length - 1;
    events[last].t = Number((events[last].t + 0.1).toFixed(3));
    const plan = planTiming(events, last, core.dt);
    expect(plan.times).toHaveLength(21);
    expect(plan.times[0]).toBeCloseTo(events[last].t - 0.3, 9);
    expect(plan.times[20]).toBeCloseTo(events[last].t + 0.3, 9);
    const costs = evaluateTiming(core, events, last, plan.times, { step: 0 }, durationSteps(core, motion), timingCostOf);
    const result = pickBest(plan, costs.map((c, i) => (plan.valid[i] ? c : null)), events[last].t);
    expect(result.best).toBeDefined();
    const valid = result.samples.filter((s) => s.cost !== null).map((s) => s.cost!);
    expect(valid.length).toBeGreaterThan(15);
    expect(result.best!.cost).toBe(Math.min(...valid));
    expect(result.best!.cost!).toBeLessThanOrEqual(result.previous.cost!);
    expect(result.best!.cost!).toBeLessThan(result.previous.cost! * 0.8); // it really improves
    // The sample's cost is what a full run at that timing gives.
    const check = structuredClone(events);
    check[last].t = result.best!.t;
    expect(runMotion(await newCore(), { ...motion, events: check }).entry!.cost).toBe(result.best!.cost);
  });

  it('does not move an event past its neighbours', async () => {
    const motion = loadMotion(PRESET_DIVE);
    const plan = planTiming(motion.events, 3, 0.002, 0.5, 11);
    plan.times.forEach((t, i) => {
      const inside = t >= motion.events[2].t && t <= motion.events[4].t;
      expect(plan.valid[i]).toBe(inside);
    });
    expect(() => planTiming(motion.events, 9, 0.002)).toThrow(/there is no event 9/);
  });
});

describe('share links', () => {
  it('carry a motion exactly and replay to the same final state', async () => {
    const motion = loadMotion(PRESET_DIVE);
    const link = motionToLink(motion, 'https://example.org/airtime/');
    expect(link.startsWith('https://example.org/airtime/#motion=')).toBe(true);
    const back = motionFromLink(link)!;
    expect(back).toEqual(motion);
    expect(runMotion(await newCore(), back).stateHash).toBe(runMotion(await newCore(), motion).stateHash);
  });

  it('say what is wrong with a cut, edited or hostile link', () => {
    const link = motionToLink(loadMotion(PRESET_DIVE), 'https://x/');
    const message = (l: string) => {
      try {
        motionFromLink(l);
      } catch (e) {
        expect(e).toBeInstanceOf(ModelError);
        return (e as Error).message;
      }
      return 'accepted';
    };
    expect(message(link.slice(0, -12))).toMatch(/^share link: the motion data is (damaged|not valid base64)/);
    expect(message(link.replace('#motion=', '#motion=<script>'))).toMatch(/characters a link cannot contain/);
    expect(message('https://x/#motion=')).toBe('share link: the link holds no motion data');
    expect(motionFromLink('https://x/#view=3')).toBeUndefined();
    // A deflate bomb: 10 MB of spaces packs into a few KB; unpacking stops at the cap.
    const bomb = motionToLink({ scene: 'platform-5m', name: ' '.repeat(10_000_000), events: [] }, 'https://x/');
    expect(message(bomb)).toMatch(/unpacks to more than 256 KiB/);
  });
});

describe('take replay', () => {
  it('keeps the entry cost as it was at each step', async () => {
    const motion = loadMotion(PRESET_DIVE);
    const core = await newCore();
    const take = new Take(core, durationSteps(core, motion));
    const r = take.simulate(motion.events);
    const touch = Math.round(r.entry!.firstTouch! / core.dt);
    const submerged = Math.round(r.entry!.submerged! / core.dt);
    expect(take.entryCostAt(touch - 1)).toBe(0);
    const mid = take.entryCostAt(Math.round((touch + submerged) / 2));
    expect(mid).toBeGreaterThan(0);
    expect(mid).toBeLessThan(r.entry!.cost);
    expect(take.entryCostAt(r.steps)).toBe(r.entry!.cost);
  });
});

describe('take snapshots', () => {
  it('give the state at any step, and restoring one goes on exactly like the take', async () => {
    const motion = loadMotion(PRESET_DIVE);
    const core = await newCore();
    const take = new Take(core, durationSteps(core, motion));
    const full = take.simulate(motion.events);
    const mid = take.stateAt(777); // between saved states, after three events
    expect(core.stateHash()).toBe(full.stateHash); // the take itself is untouched
    // A fresh take, restored from that state, continues to the same final state.
    const other = new Take(await newCore(), durationSteps(core, motion));
    other.rewind(motion.events, true);
    expect(other.restore(mid)).toBe(777);
    other.advance(Infinity);
    expect(other.last!.stateHash).toBe(full.stateHash);
    expect(Array.from(other.frame(1000))).toEqual(Array.from(take.frame(1000)));
  });
});
