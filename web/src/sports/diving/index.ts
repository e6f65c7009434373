// Diving as a sport module: the dive judge, its verdict panel, the gallery's reading of FINA codes
// and the CLI's verdict JSON.
import type { Sport } from '../sport';
import { degreeOfDifficulty5m, parseDiveCode } from './difficulty';
import { diveName, entryKind, type DiveVerdict } from './diveJudge';
import { AUDIT_HEADER, auditLine, auditMotion } from './audit';
import { judgeRecord } from './judgeRun';
import { diveTarget } from './find';
import { diveGoal } from '../goals';

const GROUPS = ['forward', 'back', 'reverse', 'inward', 'twisting'];
const round3 = (x: number) => Number(x.toFixed(3));

export const diving: Sport<DiveVerdict> = {
  id: 'diving',
  goal: diveGoal,
  judge: judgeRecord,
  view(v) {
    const details: string[] = [v.dd !== undefined ? `DD ${v.dd.toFixed(1)}` : 'no DD'];
    // The position rule's evidence: what was held, and for how long.
    details.push(`held tuck ${v.held.tuck.toFixed(2)} s, pike ${v.held.pike.toFixed(2)} s, straight ${(v.held.straightShare * 100).toFixed(0)} % of the flight`);
    if (v.entry) {
      details.push(`entry ${entryKind(v.entry)} ${v.entry.angleDeg.toFixed(0)}° from vertical`);
      if (v.entry.cost !== undefined) details.push(`cost ${v.entry.cost.toFixed(3)}`);
    } else details.push('no entry');
    return { good: v.entry ? entryKind(v.entry) === 'head first' : false, details };
  },
  noVerdict: 'no dive: the diver never left the platform',
  readCode(code) {
    const p = parseDiveCode(code);
    if (!p) return undefined;
    return {
      code: code.toUpperCase(),
      title: diveName(p.group, p.halfSomersaults, p.halfTwists, p.position),
      dd: degreeOfDifficulty5m(p.group, p.halfSomersaults, p.halfTwists, p.position),
      group: p.halfTwists > 0 ? 'twisting' : p.group,
      // First in the gallery (the paper's order), by group digit then number: "101B" < "105B" < "201A" < "5132D".
      sortKey: `1${GROUPS.indexOf(p.halfTwists > 0 ? 'twisting' : p.group)}${code.toUpperCase().padStart(5, '0')}`,
    };
  },
  findTarget: diveTarget,
  audit: { header: AUDIT_HEADER, line: (core, bundle, motion, name) => auditLine(name, auditMotion(core, bundle, motion)) },
  // The entry cost, once the upper body is under water.
  timingCost: (core) => (core.submergedTime >= 0 ? core.entryMetrics().cost : null),
  // The entry cost's integral from the first touch of the water: it grows while the body is off vertical.
  costSoFar: (core) => (core.entryMetrics().firstTouch !== undefined ? core.entryCost : null),
  toJson: (v) => ({
    code: v.code,
    name: v.name,
    dd: v.dd ?? null,
    group: v.group,
    halfSomersaults: v.halfSomersaults,
    halfTwists: v.halfTwists,
    position: v.position,
    held: { tuck: round3(v.held.tuck), pike: round3(v.held.pike), straight: round3(v.held.straight), straightShare: round3(v.held.straightShare) },
    entry: v.entry && { headFirst: v.entry.headFirst, angleDeg: Number(v.entry.angleDeg.toFixed(2)), cost: v.entry.cost ?? null },
    summary: v.summary,
  }),
};
