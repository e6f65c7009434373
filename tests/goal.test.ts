// Challenge goals (model/goal.ts, sports/goals.ts): a goal says what to do and nothing else, a broken
// or forged one is refused with the field named, and each sport reads it against a verdict.
import { describe, expect, it } from 'vitest';
import { goalFromLink, parseGoal } from '../web/src/model/goal';
import { motionToLink } from '../web/src/model/link';
import { diveGoal, courseGoal, hitGoal } from '../web/src/sports/goals';
import type { HalfpipeVerdict } from '../web/src/sports/halfpipe/halfpipeJudge';
import type { DiveVerdict } from '../web/src/sports/diving/diveJudge';
import type { RideVerdict } from '../web/src/sports/ride/rideJudge';
import { loadMotion } from './helpers';

describe('challenge goals', () => {
  it('ride in a link beside the motion, and come back out the same', () => {
    const link = motionToLink(loadMotion('motions/dive-205c.json'), 'http://x/', { stunt: '205C', within: 5 });
    expect(link).toMatch(/#motion=[^&]+&goal=/);
    expect(goalFromLink(link)).toEqual({ stunt: '205C', within: 5 });
    expect(goalFromLink(motionToLink(loadMotion('motions/dive-205c.json'), 'http://x/'))).toBeUndefined();
  });

  it('refuse a field that claims the goal met, and anything broken, naming the field', () => {
    expect(() => parseGoal('{"stunt":"205C","met":true}')).toThrow(/goal\.met: is not a goal field/);
    expect(() => parseGoal('{"stunt":205}')).toThrow(/goal\.stunt: must be a string/);
    expect(() => parseGoal('{"stunt":"205C","within":-1}')).toThrow(/goal\.within: must be degrees/);
    expect(() => parseGoal('{"gates":2.5}')).toThrow(/goal\.gates: must be a whole number/);
    expect(() => parseGoal('{}')).toThrow(/names nothing to do/);
    expect(() => parseGoal('{"stunt":')).toThrow(/goal: is not JSON/);
    expect(() => parseGoal('[1]')).toThrow(/goal: must be an object/);
    expect(() => parseGoal('{"stunt":"bs360 indy"}')).toThrow(/goal\.stunt: must be a code/);
    expect(parseGoal('{"stunt":"bs360-indy"}')).toEqual({ stunt: 'bs360-indy' });
  });

  it('are met only by what the judge says of the take', () => {
    const dive = (code: string, angleDeg: number, headFirst = true) => ({ code, entry: { headFirst, angleDeg } }) as DiveVerdict;
    const g = { stunt: '205C', within: 5 };
    expect(diveGoal.check(g, dive('205C', 2)).met).toBe(true);
    expect(diveGoal.check(g, dive('205C', 7))).toMatchObject({ met: false, why: expect.stringMatching(/7\.0° from vertical/) });
    expect(diveGoal.check(g, dive('205B', 2))).toMatchObject({ met: false, why: expect.stringMatching(/calls this take 205B/) });
    expect(diveGoal.check(g, dive('205C', 2, false)).met).toBe(false);
    expect(diveGoal.check(g, null).met).toBe(false);
    expect(diveGoal.fromVerdict(dive('205C', 1.98))).toEqual({ stunt: '205C', within: 2 });
    expect(diveGoal.describe(g)).toBe('enter a 205C within 5° of vertical');
    const ride = (ts: (number | null)[]) => ({ gates: ts.map((t) => ({ result: t === null ? 'missed' : 'passed', t })) }) as RideVerdict;
    const c = { gates: 2, seconds: 40 };
    expect(courseGoal.check(c, ride([10, null, 30])).met).toBe(true);
    expect(courseGoal.check(c, ride([10, null, 45])).met).toBe(false);
    expect(courseGoal.fromVerdict(ride([10, 31.2]))).toEqual({ gates: 2, seconds: 32 });
    expect(courseGoal.describe(c)).toBe('pass 2 gates in under 40 s');
    const hit = (code: string, landing: HalfpipeVerdict['landing']) => ({ code, landing }) as HalfpipeVerdict;
    const h = { stunt: 'bs360-indy' };
    expect(hitGoal.check(h, hit('bs360-indy', 'riding away')).met).toBe(true);
    expect(hitGoal.check(h, hit('bs360-indy', 'fall'))).toMatchObject({ met: false, why: 'bs360-indy, but a fall' });
    expect(hitGoal.check(h, hit('bs360', 'riding away')).met).toBe(false);
    expect(hitGoal.fromVerdict(hit('bs0-melon', 'riding away'))).toEqual({ stunt: 'bs0-melon' });
    expect(hitGoal.fromVerdict(hit('bs0-melon', 'hand drag'))).toBeNull();
    expect(hitGoal.describe(h)).toBe('land a bs360-indy and ride away');
  });
});
