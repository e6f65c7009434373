// `airtime audit`: the physics audit of motions (default: every preset in the index), one row each:
// angular momentum drift and fall over the free flight, the deepest self-overlap, the arm line at
// the head's entry. Shared by the CLI and the tests.
import { armLineAtHeadEntry, auditFlight, deepestSelfOverlap, type ArmLine, type FlightAudit } from '../../analysis/flightAudit';
import { judgeRun } from './judgeRun';
import type { DiveVerdict } from './diveJudge';
import type { SceneBundle } from '../../model/bundle';
import type { Motion } from '../../model/motion';
import { runMotion } from '../../sim/runMotion';
import type { SimCore } from '../../sim/SimCore';

export interface AuditRow {
  flight: FlightAudit | null;
  overlap: { depth: number; pair: [string, string] | null; t: number };
  arms: ArmLine | null;
  verdict: DiveVerdict | null;
}

export function auditMotion(core: SimCore, bundle: SceneBundle, motion: Motion): AuditRow {
  const result = runMotion(core, motion, { trajectory: true });
  const frames = result.trajectory!;
  const surface = bundle.scene.water ? bundle.scene.water.surfaceY : null;
  const c = bundle.character;
  const arms = surface !== null && c.bodies.some((b) => b.name === 'forearm_l')
    ? armLineAtHeadEntry(c, frames, surface, { torso: 'torso', head: 'head', upperArms: ['upper_arm_l', 'upper_arm_r'], forearms: ['forearm_l', 'forearm_r'] })
    : null;
  return { flight: auditFlight(c, frames, surface), overlap: deepestSelfOverlap(c, frames), arms, verdict: judgeRun(bundle, result) };
}

/** One line of the audit table (Markdown). */
export function auditLine(name: string, row: AuditRow): string {
  const f = row.flight, a = row.arms, o = row.overlap;
  const cells = [
    name,
    row.verdict?.code ?? '-',
    f ? `${(f.momentumDrift * 100).toFixed(2)} %` : '-',
    f ? `${f.fall.toFixed(3)}` : '-',
    `${(o.depth * 1000).toFixed(1)} mm${o.pair ? ` (${o.pair.join('/')})` : ''}`,
    a ? `${Math.max(a.leftDeg, a.rightDeg).toFixed(0)}° (hands ${(a.handGap * 100).toFixed(0)} cm)` : '-',
  ];
  return `| ${cells.join(' | ')} |`;
}

export const AUDIT_HEADER = '| motion | judged | L drift in flight | fall (m/s²) | deepest self-overlap | arm line at head entry |\n|---|---|---|---|---|---|';
