// Freestyle aerial skiing as a sport module: the aerials judge, its verdict panel, the gallery's
// reading of jump codes (bLTL...) and the CLI's verdict JSON.
import { touchdownLandingCost } from '../landingCost';
import type { Sport } from '../sport';
import { aerialsDD, FLIP_WORDS, jumpName, parseJumpCode, type AerialsVerdict } from './aerialsJudge';
import { judgeAerialsRecord } from './aerialsRun';
import { AERIALS_AUDIT_HEADER, aerialsAuditLine, auditJump } from './audit';
import { jumpGoal } from '../goals';
import { jumpTarget } from './find';

const round3 = (x: number) => Number(x.toFixed(3));

export const aerials: Sport<AerialsVerdict> = {
  id: 'aerials',
  goal: jumpGoal,
  findTarget: jumpTarget,
  judge: (bundle, record) => judgeAerialsRecord(bundle, record),
  view(v) {
    const details = [
      v.dd !== undefined ? `DD ${v.dd.toFixed(2)}` : 'no published DD',
      `${v.airtime.toFixed(2)} s in the air`,
      ...v.flips.map((f, i) => `flip ${i + 1}: ${FLIP_WORDS[f.position]}${Math.abs(f.twistDeg) >= 90 ? `, twist ${Math.abs(f.twistDeg).toFixed(0)}°` : ''}`),
      v.landing ?? 'still in the air',
    ];
    return { good: v.landing === 'landed', details };
  },
  noVerdict: 'no jump: the skier never left the snow',
  readCode(code) {
    const jump = parseJumpCode(code);
    if (!jump) return undefined;
    const { direction, letters } = jump;
    return {
      code,
      title: jumpName(direction, letters),
      dd: aerialsDD(direction, letters),
      group: `aerials, ${letters.length} flip${letters.length > 1 ? 's' : ''}`,
      // After the dives (the paper's order), by flips, then back before front.
      sortKey: `2${letters.length}${direction}${letters.join('')}`,
    };
  },
  // The landing: the body axis against the hill's normal at touchdown (rad), plus 1 when another
  // body than the skis touched the snow in the second after it (a hand drag, a back slap, a fall).
  // Into water: the water's body axis (pelvis to head) against upright at its first touch (rad).
  // Read only once the run is under water: the optimizer asks every few steps.
  timingCost(core) {
    if (core.bundle.scene.water) {
      if (core.submergedTime < 0) return null;
      const angle = core.entryMetrics().angleAtTouchDeg;
      return angle !== undefined ? ((180 - angle) * Math.PI) / 180 : null;
    }
    return touchdownLandingCost(core);
  },
  audit: { header: AERIALS_AUDIT_HEADER, line: (core, bundle, motion, name) => aerialsAuditLine(name, auditJump(core, bundle, motion)) },
  toJson: (v) => ({
    code: v.code,
    name: v.name,
    dd: v.dd ?? null,
    direction: v.direction,
    flips: v.flips.map((f) => ({ letter: f.letter, position: f.position, twistDeg: round3(f.twistDeg) })),
    rotationDeg: round3(v.rotationDeg),
    takeoffTime: v.takeoffTime,
    touchdownTime: v.touchdownTime,
    airtime: round3(v.airtime),
    landing: v.landing,
    touchdownTiltDeg: v.touchdownTiltDeg === null ? null : round3(v.touchdownTiltDeg),
    landingTurnDeg: v.landingTurnDeg === null ? null : round3(v.landingTurnDeg),
    summary: v.summary,
  }),
};
