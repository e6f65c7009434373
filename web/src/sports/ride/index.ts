// The gamepad snowboarder (Zhao & van de Panne 2005, section 4) as a sport module: the ride judge
// on a whole run (gates, jumps, the fall), its verdict panel, the gallery's reading of its codes
// ("ride", "bs360", "fs180-indy"), the CLI's verdict JSON and the HUD's live readout.
import type { Sport } from '../sport';
import { halfpipeName, parseHalfpipeCode } from '../halfpipe/halfpipeJudge';
import { rideReadout } from './liveReadout';
import { judgeRideRecord, rideRaceScore, type RideJump, type RideVerdict } from './rideJudge';
import { courseGoal } from '../goals';

const round3 = (x: number) => Number(x.toFixed(3));

function jumpLine(j: RideJump): string {
  const grab = j.grab ? `${j.grab.name} (${j.grab.hand} hand on the ${j.grab.zone}) ${j.grab.holdTime.toFixed(2)} s` : 'no grab';
  const spin = `${Math.abs(j.spinExactDeg).toFixed(0)}° ${j.direction}`;
  return `${j.takeoffTime.toFixed(1)} s: ${j.name}, ${j.airtime.toFixed(2)} s, ${j.height.toFixed(2)} m, ${spin}, ${grab}, ${j.landing ?? (j.touchdownTime === null ? 'still in the air' : 'down too late to judge the landing')}`;
}

export const ride: Sport<RideVerdict> = {
  id: 'ride',
  goal: courseGoal,
  judge: (bundle, record) => judgeRideRecord(bundle, record),
  view(v) {
    const missed = (v.gates ?? []).map((g, i) => (g.result && g.result !== 'passed' ? `${i + 1} ${g.result}` : '')).filter(Boolean);
    const details = [
      ...(v.gates ? [`${v.gatesPassed}/${v.gates.length} gates passed${missed.length ? `; ${missed.join(', ')}` : ''}`] : []),
      ...(v.jumps.length ? v.jumps.map(jumpLine) : ['no jumps']),
      v.fall ? `fell at ${v.fall.t.toFixed(1)} s (${v.fall.body} on the snow)` : 'no fall',
      `${v.time.toFixed(1)} s, ${v.distance.toFixed(0)} m, top speed ${(v.topSpeed * 3.6).toFixed(0)} km/h`,
    ];
    return { good: v.fall === null, details };
  },
  noVerdict: 'no run: nothing was simulated',
  readCode(code) {
    if (code === 'ride') return { code, title: 'ride', group: 'Snowboard (gamepad)', sortKey: '4-ride' };
    const hit = parseHalfpipeCode(code);
    if (!hit) return undefined;
    return {
      code,
      title: halfpipeName(hit.direction, hit.spinDeg, hit.grab),
      group: 'Snowboard (gamepad)',
      // After a plain ride, by spin, then grabbed after plain.
      sortKey: `4${String(hit.spinDeg).padStart(4, '0')}${hit.grab ? 1 : 0}${code}`,
    };
  },
  // The gamepad mode has no timing optimization.
  timingCost: () => null,
  raceScore: rideRaceScore,
  liveReadout: rideReadout,
  toJson: (v) => ({
    code: v.code,
    name: v.name,
    gates: v.gates && v.gates.map((g) => ({ result: g.result, t: g.t === null ? null : round3(g.t) })),
    gatesPassed: v.gatesPassed,
    gatesMissed: v.gatesMissed,
    jumps: v.jumps.map((j) => ({
      code: j.code,
      name: j.name,
      takeoffTime: round3(j.takeoffTime),
      touchdownTime: j.touchdownTime === null ? null : round3(j.touchdownTime),
      airtime: round3(j.airtime),
      height: round3(j.height),
      spinDeg: j.spinDeg,
      spinExactDeg: round3(j.spinExactDeg),
      direction: j.direction,
      grab: j.grab && { name: j.grab.name, hand: j.grab.hand, zone: j.grab.zone, holdTime: round3(j.grab.holdTime) },
      landing: j.landing,
    })),
    best: v.best,
    fall: v.fall && { t: round3(v.fall.t), body: v.fall.body, distance: round3(v.fall.distance) },
    time: round3(v.time),
    topSpeed: round3(v.topSpeed),
    distance: round3(v.distance),
    summary: v.summary,
  }),
};
