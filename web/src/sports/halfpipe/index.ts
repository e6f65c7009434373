// Half-pipe snowboarding as a sport module: the half-pipe judge, its verdict panel, the gallery's
// reading of hit codes (bs360-indy...) and the CLI's verdict JSON.
import { touchdownLandingCost } from '../landingCost';
import type { Sport } from '../sport';
import { halfpipeName, parseHalfpipeCode, type HalfpipeVerdict } from './halfpipeJudge';
import { judgeHalfpipeRecord } from './halfpipeRun';
import { hitTarget } from './find';
import { hitGoal } from '../goals';

const round3 = (x: number) => Number(x.toFixed(3));

export const halfpipe: Sport<HalfpipeVerdict> = {
  id: 'halfpipe',
  judge: (bundle, record) => judgeHalfpipeRecord(bundle, record),
  view(v) {
    const details = [
      `${v.spinDeg}° ${v.direction}${v.alleyOop ? ' (alley-oop)' : ''} off the ${v.wall} wall`,
      v.grab ? `${v.grab.name}: ${v.grab.hand} hand on the ${v.grab.zone}, held ${v.grab.holdTime.toFixed(2)} s` : 'no grab',
      `${v.amplitude.toFixed(1)} m above the coping, ${v.airtime.toFixed(2)} s in the air`,
      v.landing ? (v.landing === 'fall' && v.caughtEdge ? `fall: caught the ${v.caughtEdge} edge` : v.landing)
        : v.touchdownTime === null ? 'still in the air' : 'down too late to judge the landing (less than 1 s of the run after it)',
    ];
    return { good: v.landing === 'riding away', details };
  },
  noVerdict: 'no hit: the rider never went above the coping off a wall',
  readCode(code) {
    const hit = parseHalfpipeCode(code);
    if (!hit) return undefined;
    return {
      code,
      title: halfpipeName(hit.direction, hit.spinDeg, hit.grab),
      group: 'half-pipe',
      // After the dives and the jumps, by spin, then grabbed after plain.
      sortKey: `3${String(hit.spinDeg).padStart(4, '0')}${hit.grab ? 1 : 0}${code}`,
    };
  },
  // The landing: the rider's axis (feet to head) against the snow's normal under the board at
  // touchdown (rad), plus 1 when another body than the board touched the snow in the second after
  // it (a hand drag, a fall): the paper's wall landing, square to the transition.
  timingCost: touchdownLandingCost,
  findTarget: hitTarget,
  goal: hitGoal,
  toJson: (v) => ({
    code: v.code,
    name: v.name,
    spinDeg: v.spinDeg,
    spinExactDeg: round3(v.spinExactDeg),
    direction: v.direction,
    wall: v.wall,
    alleyOop: v.alleyOop,
    grab: v.grab && { name: v.grab.name, hand: v.grab.hand, zone: v.grab.zone, holdTime: round3(v.grab.holdTime) },
    amplitude: round3(v.amplitude),
    takeoffTime: v.takeoffTime,
    touchdownTime: v.touchdownTime,
    airtime: round3(v.airtime),
    landing: v.landing,
    caughtEdge: v.caughtEdge,
    touchdownMisalignmentDeg: v.touchdownMisalignmentDeg === null ? null : round3(v.touchdownMisalignmentDeg),
    summary: v.summary,
  }),
};
