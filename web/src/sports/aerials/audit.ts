// `airtime audit` for aerial jumps: one row per motion with the judge's verdict, the speed at
// take-off, the time in the air, the apex of the centre of mass above its take-off height, the
// distance flown, the angular momentum at take-off and its drift in flight (air drag acts, so some
// drift is physics), the landing's impact (the touchdown sensor's peak force, in body weights) and
// the landing.
import { momentumOf } from '../../analysis/flightAudit';
import type { SceneBundle } from '../../model/bundle';
import type { Motion } from '../../model/motion';
import { runMotion } from '../../sim/runMotion';
import type { SimCore } from '../../sim/SimCore';
import type { AerialsVerdict } from './aerialsJudge';
import { judgeAerialsRun } from './aerialsRun';

export interface AerialsAuditRow {
  verdict: AerialsVerdict | null;
  /** Centre-of-mass speed at take-off, m/s, and its vertical part. */
  takeoffSpeed: number;
  takeoffRise: number;
  /** Highest centre of mass in the flight above its take-off height, m. */
  apex: number;
  /** Horizontal centre-of-mass travel from take-off to touchdown, m. */
  distance: number;
  /** |L| at take-off, kg m^2/s. */
  momentum: number;
  /** Largest |L(t) - L(take-off)| / |L(take-off)| in the flight. */
  momentumDrift: number;
  /** The touchdown sensor's peak force of the snow in the landing window, body weights (null: none). */
  impact: number | null;
}

export function auditJump(core: SimCore, bundle: SceneBundle, motion: Motion): AerialsAuditRow {
  const result = runMotion(core, motion, { trajectory: true });
  const verdict = judgeAerialsRun(bundle, result);
  const impact = core.touchdown()?.impact ?? null;
  const frames = result.trajectory!;
  const c = bundle.character;
  const at = (t: number) => Math.min(frames.length - 1, Math.max(0, Math.round(t / result.trajectoryDt)));
  if (!verdict) return { verdict, takeoffSpeed: 0, takeoffRise: 0, apex: 0, distance: 0, momentum: 0, momentumDrift: 0, impact };
  const from = at(verdict.takeoffTime) + 1; // the first frame in the air
  const to = verdict.touchdownTime === null ? frames.length - 1 : at(verdict.touchdownTime);
  const m0 = momentumOf(c, frames[from].bodies.flat());
  const norm = (v: readonly number[]) => Math.hypot(v[0], v[1], v[2]);
  let apex = -Infinity, drift = 0;
  for (let k = from; k <= to; k++) {
    const m = momentumOf(c, frames[k].bodies.flat());
    apex = Math.max(apex, m.com[1] - m0.com[1]);
    // The last few frames meet the ground: the drift is read before contact forces act.
    if (k < to - 1) drift = Math.max(drift, norm([m.L[0] - m0.L[0], m.L[1] - m0.L[1], m.L[2] - m0.L[2]]) / norm(m0.L));
  }
  const m1 = momentumOf(c, frames[to].bodies.flat());
  return {
    verdict,
    takeoffSpeed: norm(m0.vcom),
    takeoffRise: m0.vcom[1],
    apex,
    distance: Math.hypot(m1.com[0] - m0.com[0], m1.com[2] - m0.com[2]),
    momentum: norm(m0.L),
    momentumDrift: drift,
    impact,
  };
}

export const AERIALS_AUDIT_HEADER =
  '| motion | judged | take-off speed | in the air | apex | distance | L at take-off | L drift in flight | impact | landing |\n|---|---|---|---|---|---|---|---|---|---|';

export function aerialsAuditLine(name: string, r: AerialsAuditRow): string {
  const v = r.verdict;
  const cells = v
    ? [name, v.code || '-', `${r.takeoffSpeed.toFixed(1)} m/s`, `${v.airtime.toFixed(2)} s`, `${r.apex.toFixed(1)} m`,
      `${r.distance.toFixed(1)} m`, `${r.momentum.toFixed(0)} kg m²/s`, `${(r.momentumDrift * 100).toFixed(1)} %`,
      r.impact === null ? '-' : `${r.impact.toFixed(1)} BW`, v.landing ?? 'in the air']
    : [name, 'no jump', '-', '-', '-', '-', '-', '-', '-', '-'];
  return `| ${cells.join(' | ')} |`;
}
