// The sports' readings of a challenge's goal (model/goal.ts): in words, and met or not by a verdict.
// A stunt goal asks for the judge's code, and for a dive the entry (for a jump the landing) within
// so many degrees of vertical; a course goal asks for gates passed, and by when.
import type { Goal } from '../model/goal';
import type { DiveVerdict } from './diving/diveJudge';
import type { AerialsVerdict } from './aerials/aerialsJudge';
import type { RideVerdict } from './ride/rideJudge';
import type { HalfpipeVerdict } from './halfpipe/halfpipeJudge';
import type { Verdict } from './sport';

type Check = { met: boolean; why: string };

function stunt(goal: Goal, verdict: Verdict | null): Check | null {
  if (goal.stunt === undefined) return null;
  if (!verdict) return { met: false, why: 'no verdict yet: play the take to its end' };
  if (verdict.code.toUpperCase() !== goal.stunt.toUpperCase()) return { met: false, why: `the judge calls this take ${verdict.code || 'nothing'}, not ${goal.stunt}` };
  return { met: true, why: `the judge calls it ${verdict.code}` };
}

export const diveGoal = {
  describe: (g: Goal) => `enter a ${g.stunt ?? 'dive'}${g.within !== undefined ? ` within ${g.within}° of vertical` : ''}`,
  check(g: Goal, v: DiveVerdict | null): Check {
    const s = stunt(g, v) ?? { met: false, why: 'a dive goal names a dive' };
    if (!s.met || !v) return s;
    if (!v.entry || !v.entry.headFirst) return { met: false, why: `${v.code}, but not head first into the water` };
    if (g.within !== undefined && v.entry.angleDeg > g.within) return { met: false, why: `${v.code}, entering ${v.entry.angleDeg.toFixed(1)}° from vertical (the goal: ${g.within}°)` };
    return { met: true, why: `${v.code}, head first ${v.entry.angleDeg.toFixed(1)}° from vertical` };
  },
  fromVerdict: (v: DiveVerdict): Goal | null => (v.code && v.entry?.headFirst ? { stunt: v.code, within: Math.max(1, Math.ceil(v.entry.angleDeg)) } : null),
};

export const jumpGoal = {
  describe: (g: Goal) => `land a ${g.stunt ?? 'jump'}${g.within !== undefined ? ` within ${g.within}° of upright` : ''}`,
  check(g: Goal, v: AerialsVerdict | null): Check {
    const s = stunt(g, v) ?? { met: false, why: 'a jump goal names a jump' };
    if (!s.met || !v) return s;
    if (v.landing !== 'landed') return { met: false, why: `${v.code}, but ${v.landing === null ? 'not down yet' : `a ${v.landing}`}` };
    if (g.within !== undefined && (v.touchdownTiltDeg ?? 0) > g.within) return { met: false, why: `${v.code} landed ${v.touchdownTiltDeg!.toFixed(0)}° off upright (the goal: ${g.within}°)` };
    return { met: true, why: `${v.code}, landed` };
  },
  fromVerdict: (v: AerialsVerdict): Goal | null => (v.code && v.landing === 'landed' ? { stunt: v.code } : null),
};

export const hitGoal = {
  describe: (g: Goal) => `land a ${g.stunt ?? 'hit'} and ride away`,
  check(g: Goal, v: HalfpipeVerdict | null): Check {
    const s = stunt(g, v) ?? { met: false, why: 'a half-pipe goal names a hit (bs360-indy)' };
    if (!s.met || !v) return s;
    if (v.landing !== 'riding away') return { met: false, why: `${v.code}, but ${v.landing === null ? 'not down yet' : v.landing === 'fall' ? 'a fall' : `a ${v.landing}`}` };
    return { met: true, why: `${v.code}, riding away` };
  },
  fromVerdict: (v: HalfpipeVerdict): Goal | null => (v.code && v.landing === 'riding away' ? { stunt: v.code } : null),
};

export const courseGoal = {
  describe: (g: Goal) => `pass ${g.gates ?? 0} gates${g.seconds !== undefined ? ` in under ${g.seconds} s` : ''}`,
  check(g: Goal, v: RideVerdict | null): Check {
    if (g.gates === undefined) return stunt(g, v) ?? { met: false, why: 'a course goal names gates' };
    if (!v || !v.gates) return { met: false, why: 'no gates passed yet' };
    const passed = v.gates.filter((x) => x.result === 'passed' && x.t !== null && (g.seconds === undefined || x.t <= g.seconds)).length;
    return passed >= g.gates
      ? { met: true, why: `${passed} gates passed${g.seconds !== undefined ? ` by ${g.seconds} s` : ''}` }
      : { met: false, why: `${passed} of ${g.gates} gates${g.seconds !== undefined ? ` by ${g.seconds} s` : ''}` };
  },
  fromVerdict(v: RideVerdict): Goal | null {
    const times = (v.gates ?? []).filter((x) => x.result === 'passed' && x.t !== null).map((x) => x.t!);
    return times.length ? { gates: times.length, seconds: Math.ceil(Math.max(...times)) } : null;
  },
};
