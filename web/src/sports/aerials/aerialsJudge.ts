// The aerials judge: names a freestyle aerial jump from the simulated poses alone, as the FIS code
// grammar reads it (research notes, snow-sports-data.md 2.1-2.3):
// - Flight: the longest run of samples in which nothing touches the snow; take-off just before
//   it, touchdown just after.
// - Direction and flips: the torso's long axis turning in the plane of "up" and the horizontal
//   direction of travel at take-off; forward is a front flip (f), backward a back flip (b), and
//   the flips are the rotation's whole turns.
// - Each flip in turn (its share of the rotation): the twist turned about the torso's own axis in
//   it, and the position held in it for at least 0.15 s (tuck T when hips and knees are both bent
//   past 90°, pike P when the hips are with the knees within 35° of straight, else layout L). A
//   twist replaces the flip's letter: H a half (from 90°), F a full (from 270°), dF a double full
//   (from 630°), the flip then being laid out.
// - DD: back jumps by the additive rule fitted to the CFSA values (2.05 / 2.65 / 3.30 for one to
//   three layouts; a tuck -0.05, a full +0.25, a double full +0.65). Front jumps, pikes and halves
//   have no published value: no DD, said so.
// - Landing, from what touches the snow in the first second after touchdown: only the skis,
//   landed, if the torso was within 45° of the skis' normal at touchdown and turned no more than
//   90° in that second (else it came down over- or under-rotated and pivoted over the skis: a
//   fall); a forearm, a hand drag; the pelvis, torso or upper arms with the skier upright again
//   at the end of that second, a back slap; anything else (the head, or still down), a fall.
//   Into water (summer training), from the entry alone, since everything goes under in that
//   second: the skis in first with the torso within 30° of upright, landed; within 75°, a back
//   slap (the body meets the water flat); beyond, or head first, a fall.
import { angleBetween, dot, rotate, twistBetween, wrapAngle, type V3 } from '../../analysis/geometry';

export interface AerialsSample {
  t: number;
  /** Per body position (3) then quaternion x, y, z, w (4), `stride` apart. */
  bodies: ArrayLike<number>;
  /** Bodies touching the surroundings at this sample. */
  touching: readonly number[];
}

export interface AerialsBodies {
  pelvis: number;
  torso: number;
  head: number;
  thighs: [number, number];
  shanks: [number, number];
  skis: [number, number];
  forearms: [number, number];
  upperArms: [number, number];
}

export type FlipPosition = 'L' | 'T' | 'P';
export type Landing = 'landed' | 'hand drag' | 'back slap' | 'fall';

export interface FlipVerdict {
  /** The code's letter for this flip: the position, or the twist that replaces it. */
  letter: string;
  position: FlipPosition;
  twistDeg: number;
}

export interface AerialsVerdict {
  /** e.g. "bLTL"; "" when the jump has no whole flip. */
  code: string;
  name: string;
  direction: 'b' | 'f' | null;
  flips: FlipVerdict[];
  rotationDeg: number;
  dd?: number;
  takeoffTime: number;
  touchdownTime: number | null;
  airtime: number;
  /** Null when the run ends in the air. */
  landing: Landing | null;
  /** On snow: the torso against the skis' normal at touchdown, and the somersault it turned in the
   *  landing window, degrees (null in the air or into water). */
  touchdownTiltDeg: number | null;
  landingTurnDeg: number | null;
  summary: string;
}

export const AERIALS_RULES = {
  bent: 90, pikeKnee: 35, hold: 0.15, half: 90, full: 270, rudy: 450, doubleFull: 630, upright: 45, landingWindow: 1,
  waterUpright: 30, waterSlap: 75, landingOffSkis: 45, landingTurn: 90,
} as const;
const DEG = 180 / Math.PI;
/** The word for each letter of the code. */
export const FLIP_WORDS: Record<string, string> = { L: 'layout', T: 'tuck', P: 'pike', H: 'half', F: 'full', Ru: 'rudy', dF: 'double full' };

/** "back layout-tuck-layout" for b + [L, T, L]. */
export function jumpName(direction: 'b' | 'f', letters: readonly string[]): string {
  return `${direction === 'b' ? 'back' : 'front'} ${letters.map((l) => FLIP_WORDS[l]).join('-')}`;
}

/** A jump code read back: "bLTL" is b and [L, T, L]; undefined when it is not one (1 to 3 flips). */
export function parseJumpCode(code: string): { direction: 'b' | 'f'; letters: string[] } | undefined {
  const m = /^([bf])((?:dF|Ru|[LTPFH]){1,3})$/.exec(code);
  return m ? { direction: m[1] as 'b' | 'f', letters: m[2].match(/dF|Ru|[LTPFH]/g)! } : undefined;
}

/** The DD of a back jump by the additive rule; undefined where no value is published. */
export function aerialsDD(direction: 'b' | 'f', letters: readonly string[]): number | undefined {
  if (direction !== 'b' || letters.length < 1 || letters.length > 3) return undefined;
  if (letters.some((l) => l === 'P' || l === 'H' || l === 'Ru')) return undefined;
  let dd = [2.05, 2.65, 3.3][letters.length - 1];
  for (const l of letters) dd += l === 'T' ? -0.05 : l === 'F' ? 0.25 : l === 'dF' ? 0.65 : 0;
  return Math.round(dd * 100) / 100;
}

/** `into` says what the skier lands in: snow (the default) or water, where `touching` marks the
 * bodies in the water. */
export function judgeAerials(input: {
  samples: readonly AerialsSample[];
  stride: number;
  bodies: AerialsBodies;
  into?: 'snow' | 'water';
}): AerialsVerdict | null {
  const { samples, stride, bodies: B } = input;
  const R = AERIALS_RULES;
  // The flight: the longest run of samples touching nothing.
  let from = -1, to = -1;
  for (let k = 0, start = -1; k <= samples.length; k++) {
    const free = k < samples.length && samples[k].touching.length === 0;
    if (free && start < 0) start = k;
    if (!free && start >= 0) {
      if (k - start > to - from + 1 || from < 0) [from, to] = [start, k - 1];
      start = -1;
    }
  }
  if (from < 1 || to - from < 2) return null;
  const takeoff = from - 1;
  const touchdown = to + 1 < samples.length ? to + 1 : null;
  const at = (b: number) => b * stride + 3;
  const pos = (k: number, b: number): V3 => {
    const p = samples[k].bodies;
    return [p[b * stride], p[b * stride + 1], p[b * stride + 2]];
  };
  const up: V3 = [0, 1, 0];
  const ahead = Math.min(to, takeoff + 5);
  const p0 = pos(takeoff, B.pelvis), p1 = pos(ahead, B.pelvis);
  const hx = p1[0] - p0[0], hz = p1[2] - p0[2], hl = Math.hypot(hx, hz) || 1;
  const travel: V3 = [hx / hl, 0, hz / hl];

  const axisOf = (k: number) => rotate(samples[k].bodies, at(B.torso), [0, 1, 0]);
  const plane = (k: number) => {
    const a = axisOf(k);
    return Math.atan2(dot(a, travel), dot(a, up));
  };
  // Rotation and twist per sample, then shared out among the flips.
  const steps: { rotation: number; twist: number; hip: number; knee: number; dt: number }[] = [];
  let prev = plane(takeoff), prevAxis = axisOf(takeoff);
  let prevQ = quat(samples[takeoff].bodies, at(B.torso));
  let rotation = 0;
  for (let k = takeoff + 1; k <= to; k++) {
    const b = samples[k].bodies;
    const a = plane(k);
    const d = wrapAngle(a - prev);
    prev = a;
    rotation += d;
    const q = quat(b, at(B.torso));
    const axis = axisOf(k);
    const twist = twistBetween(prevQ, q, prevAxis, axis);
    prevQ = q;
    prevAxis = axis;
    let hip = 0, knee = 0;
    const pelvisDown = rotate(b, at(B.pelvis), [0, -1, 0]);
    for (let side = 0; side < 2; side++) {
      const thigh = rotate(b, at(B.thighs[side]), [0, -1, 0]);
      const shank = rotate(b, at(B.shanks[side]), [0, -1, 0]);
      hip += (angleBetween(pelvisDown, thigh) * DEG) / 2;
      knee += (angleBetween(thigh, shank) * DEG) / 2;
    }
    steps.push({ rotation: Math.abs(rotation), twist, hip, knee, dt: samples[k].t - samples[k - 1].t });
  }
  const total = Math.abs(rotation);
  const flipCount = Math.round((total * DEG) / 360);
  const direction = flipCount > 0 ? (rotation > 0 ? 'f' : 'b') : null;
  const flips: FlipVerdict[] = [];
  for (let f = 0; f < flipCount; f++) {
    let twist = 0, tuckRun = 0, pikeRun = 0, tuck = 0, pike = 0;
    for (const s of steps) {
      const k = Math.min(flipCount - 1, Math.floor((s.rotation / total) * flipCount));
      if (k !== f) {
        tuckRun = pikeRun = 0;
        continue;
      }
      twist += s.twist;
      const tucked = s.hip > R.bent && s.knee > R.bent, piked = s.hip > R.bent && s.knee < R.pikeKnee;
      tuckRun = tucked ? tuckRun + s.dt : 0;
      pikeRun = piked ? pikeRun + s.dt : 0;
      tuck = Math.max(tuck, tuckRun);
      pike = Math.max(pike, pikeRun);
    }
    const position: FlipPosition = tuck >= R.hold ? 'T' : pike >= R.hold ? 'P' : 'L';
    const t = Math.abs(twist) * DEG;
    // The twist rounded to the nearest half: a full lands facing the way it took off, a half or a
    // rudy (1½) facing back up the hill.
    const letter = t >= R.doubleFull ? 'dF' : t >= R.rudy ? 'Ru' : t >= R.full ? 'F' : t >= R.half ? 'H' : position;
    flips.push({ letter, position, twistDeg: twist * DEG });
  }
  const letters = flips.map((f) => f.letter);
  const code = direction ? direction + letters.join('') : '';
  const name = direction ? jumpName(direction, letters) : 'no whole flip';
  const dd = direction ? aerialsDD(direction, letters) : undefined;

  let landing: Landing | null = null;
  let touchdownTilt: number | null = null, landingTurn: number | null = null;
  if (touchdown !== null && input.into === 'water') {
    const tilt = angleBetween(axisOf(touchdown), up) * DEG;
    const first = samples[touchdown].touching;
    const feetFirst = first.some((b) => B.skis.includes(b)) && !first.includes(B.head);
    landing = feetFirst && tilt <= R.waterUpright ? 'landed' : feetFirst && tilt <= R.waterSlap ? 'back slap' : 'fall';
  } else if (touchdown !== null) {
    const end = samples.findIndex((s) => s.t > samples[touchdown].t + R.landingWindow - 1e-9);
    const last = end < 0 ? samples.length - 1 : end - 1;
    const touched = new Set<number>();
    for (let k = touchdown; k <= last; k++) for (const b of samples[k].touching) touched.add(b);
    const upright = dot(axisOf(last), up) > Math.cos(R.upright / DEG);
    const back = [B.pelvis, B.torso, ...B.upperArms].some((b) => touched.has(b));
    const hand = B.forearms.some((b) => touched.has(b));
    const other = [...touched].some((b) => !B.skis.includes(b));
    // Over the skis: the torso against the skis' normal (their local up) at touchdown, and the
    // somersault it turns on through the window.
    const skiUp = B.skis.map((s) => rotate(samples[touchdown].bodies, at(s), up));
    const normal: V3 = [skiUp[0][0] + skiUp[1][0], skiUp[0][1] + skiUp[1][1], skiUp[0][2] + skiUp[1][2]];
    touchdownTilt = angleBetween(axisOf(touchdown), normal) * DEG;
    let turn = 0;
    for (let k = touchdown + 1, p = plane(touchdown); k <= last; k++) {
      const a = plane(k);
      turn += wrapAngle(a - p);
      p = a;
    }
    landingTurn = Math.abs(turn) * DEG;
    const overturned = touchdownTilt > R.landingOffSkis || landingTurn > R.landingTurn;
    if (!other) landing = overturned ? 'fall' : 'landed';
    else if (touched.has(B.head) || !upright) landing = 'fall';
    else if (back) landing = 'back slap';
    else if (hand) landing = 'hand drag';
    else landing = 'fall';
  }
  const airtime = samples[to].t - samples[takeoff].t;
  const summary = [
    code ? `${code} (${name})` : name,
    dd !== undefined ? `DD ${dd.toFixed(2)}` : 'no published DD',
    `${airtime.toFixed(2)} s in the air`,
    landing ?? 'still in the air',
  ].join(', ');
  return {
    code, name, direction, flips, rotationDeg: rotation * DEG, dd,
    takeoffTime: samples[takeoff].t, touchdownTime: touchdown === null ? null : samples[touchdown].t,
    airtime, landing, touchdownTiltDeg: touchdownTilt, landingTurnDeg: landingTurn, summary,
  };
}

function quat(b: ArrayLike<number>, at: number): [number, number, number, number] {
  return [b[at], b[at + 1], b[at + 2], b[at + 3]];
}
