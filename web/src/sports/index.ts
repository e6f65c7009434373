// The sport modules by the id scene files name; the one place that lists them.
import type { SceneBundle } from '../model/bundle';
import type { RunResult } from '../sim/runMotion';
import type { SimCore } from '../sim/SimCore';
import type { Take } from '../sim/Take';
import { aerials } from './aerials';
import { diving } from './diving';
import { halfpipe } from './halfpipe';
import { recordOfRun } from './record';
import { ride } from './ride';
import type { Sport, Verdict } from './sport';

const SPORTS: Record<string, Sport<any>> = { [diving.id]: diving, [aerials.id]: aerials, [halfpipe.id]: halfpipe, [ride.id]: ride }; // eslint-disable-line @typescript-eslint/no-explicit-any

export const SPORT_IDS = Object.keys(SPORTS);

/** The module of a scene's sport; undefined for a sport with none yet (nothing to judge). */
export function sportOf(bundle: SceneBundle): Sport | undefined {
  return SPORTS[bundle.scene.sport];
}

export function sportById(id: string): Sport | undefined {
  return SPORTS[id];
}

/** The verdict on a runMotion result recorded with its trajectory, by the scene's sport. */
export function judgeRun(bundle: SceneBundle, result: RunResult): Verdict | null {
  const sport = sportOf(bundle);
  const record = recordOfRun(bundle, result);
  return sport && record ? sport.judge(bundle, record, result.entry) : null;
}

/** The scene's sport's verdict on the simulated part of a take (null without a sport module). */
export function judgeTake(take: Take): Verdict | null {
  const core = take.core;
  const sport = sportOf(core.bundle);
  return sport ? sport.judge(core.bundle, take.record(), core.bundle.scene.water ? core.entryMetrics() : undefined) : null;
}

/** How good the simulated part of a take is to race against (sport.raceScore; else its length). */
export function raceScoreOf(take: Take): number {
  const sport = sportOf(take.core.bundle);
  if (!sport?.raceScore) return take.length;
  const v = judgeTake(take);
  return v ? sport.raceScore(v) : -Infinity;
}

/** The scene's sport's cost as it builds up through a run (Sport.costSoFar, else its timing cost):
 *  the plot panel's series, read by the probe run. */
export function costSoFarOf(core: SimCore): number | null {
  const sport = sportOf(core.bundle);
  return (sport?.costSoFar ? sport.costSoFar(core) : sport?.timingCost(core)) ?? null;
}

/** The scene's sport's timing cost of the run on `core` so far (null while unknown, or without a sport). */
export function timingCostOf(core: SimCore): number | null {
  return sportOf(core.bundle)?.timingCost(core) ?? null;
}
