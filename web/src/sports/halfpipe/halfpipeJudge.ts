// The half-pipe judge: names a snowboard hit from the simulated poses and contacts alone, as the
// research notes read half-pipe air (snow-sports-data.md 3.2-3.3). Pure: the scene's adapter hands
// it the samples, the body indices by name, the stance, the coping's height and the downhill
// direction.
//
// - The hit: the first airborne phase of the board (its body's contact bit clear) that lasts at
//   least 0.3 s, starts from a wall and goes above the coping. Take-off is the last sample the board
//   touched, touchdown the next sample it touches (null when the record ends in the air). "From a
//   wall": at take-off the board's normal (its local +Y) leans at least 30° across the pipe (its
//   component along the across-pipe direction is at least 0.5), which the flat bottom, the deck and
//   the start ramp never give. "Above the coping": the board's centre rises above copingY(x, z).
// - The wall: the board's normal at take-off points away from the wall, toward the pipe's middle.
//   The backside wall is the one behind the rider's back riding straight down (regular: the left
//   wall looking downhill; goofy: the right one).
// - Spin: the yaw of the board's long axis (local X) about world up, its horizontal projection
//   followed from take-off to touchdown and unwrapped (samples where the axis is within ~78° of
//   vertical have no yaw and are skipped). Reported exactly and rounded to the nearest multiple of
//   180 (`spinDeg`, unsigned). Direction: for a REGULAR rider BACKSIDE is CLOCKWISE seen from above,
//   i.e. a negative rotation about +Y; frontside is counter-clockwise (positive). For GOOFY it is
//   the opposite: backside is counter-clockwise (positive about +Y). (The back crosses the
//   direction of travel first: notes 3.3.) A hit that rounds to no spin takes the wall's
//   direction (a backside air on the backside wall). A spin against the wall's direction is an
//   alley-oop (said in the summary; not in the code).
// - Grabs: a hand's point (the forearm's [0, -0.17, 0], as the grips use) within 0.12 m of a board
//   zone, in the air (between take-off and touchdown). Zones in the board's frame: the toe edge
//   (the segment local z = +w/2, |x| < 0.25, between the bindings), the heel edge (z = -w/2, same
//   x), the nose (local x from 0.55 to the end on the nose side, the whole width) and the tail (the
//   same on the other side). The nose is local +X for a regular rider and local -X for goofy; the
//   front hand is the hand on the nose side (regular: forearm_l; goofy: forearm_r). Names (notes
//   3.3 grab table): rear hand, toe edge = indy when backside, else frontside grab; front hand,
//   toe edge = mute; front hand, heel edge = melon; rear hand, heel edge = stalefish (not in the
//   notes' table: the usual name); either hand on the nose = nose grab, on the tail = tail grab.
//   The verdict reports the longest unbroken grab (one hand, one zone) and how long it was held:
//   each sample in it counts for the time to the next sample.
// - Amplitude: the highest height of the board's centre above copingY at its x, z, take-off to
//   touchdown; airtime: touchdown's time less take-off's.
// - Landing, from the second after touchdown: only the board touches and the torso stays within
//   50° of upright: riding away; a forearm or upper arm touches too but nothing else and the torso
//   stays within 50°: hand drag; anything else: fall. A record that ends inside that second with
//   nothing wrong yet has no landing (null): a touchdown on the last sample is not a ride-away.
//   "Upright" is the torso's long axis (local +Y) against the BOARD'S NORMAL at the same sample,
//   not world up: a rider riding away down a steep wall stands square to the wall. A fall that
//   follows the board tipping over one edge says which: the board's roll about its own long axis
//   from touchdown to the fall's first sign (another body touching, or the torso past 50°), a
//   positive rotation about local +X (toe edge down) of at least 20° being the toe edge, negative
//   the heel edge.
// - Touchdown misalignment: the angle between the board's long axis and the board centre's
//   velocity into touchdown (the last sample interval), both projected onto the plane of the
//   board (perpendicular to its normal: the horizontal plane on flat snow), folded so that 0° and
//   180° both count as aligned (riding fakie is fine): 0..90°.
//
// The code: `<bs|fs><spin>` with the rounded spin in degrees, then `-<grab>` when grabbed, the grab
// as a token: indy, frontside-grab, mute, melon, stalefish, nose-grab, tail-grab. So "bs360",
// "bs360-indy", "fs0-mute", "bs0-melon", "fs180-frontside-grab". A hit that rounds to no spin keeps
// its direction ("bs0-indy": a backside air with an indy). The name reads it out: "backside 360
// indy", "frontside mute", "backside straight air", "frontside 180 grab" (a frontside grab's own
// "frontside" said once), "frontside grab".
//
// The paper's palette (HALFPIPE_STUNTS): "grab front" is the REAR hand on the TOE edge between the
// bindings (the board's front side is its toe side): an indy on a backside hit, a frontside grab
// on a frontside one. "Grab back" is the FRONT hand on the HEEL edge: a melon.
import { angleBetween, dot, rotate, rotateInverse, twistBetween, wrapAngle, type V3 } from '../../analysis/geometry';
import { SAMPLE_STRIDE, type RecordSample } from '../record';
import type { Verdict } from '../sport';

export type Stance = 'regular' | 'goofy';
export type Side = 'backside' | 'frontside';
export type BoardZone = 'toe' | 'heel' | 'nose' | 'tail';
export type GrabName = 'indy' | 'frontside grab' | 'mute' | 'melon' | 'stalefish' | 'nose grab' | 'tail grab';
export type HalfpipeLanding = 'riding away' | 'hand drag' | 'fall';

export interface HalfpipeBodies {
  board: number;
  pelvis: number;
  torso: number;
  head: number;
  forearmL: number;
  forearmR: number;
  thighL: number;
  thighR: number;
  shankL: number;
  shankR: number;
  upperArmL: number;
  upperArmR: number;
}

export interface HalfpipeInfo {
  /** Body indices, taken from the character's body names. */
  body: HalfpipeBodies;
  stance: Stance;
  /** World height of the coping (the top of the walls) at that point along the pipe. */
  copingY(x: number, z: number): number;
  /** Unit vector down the pipe, its horizontal part (normalised here). */
  downhill: [number, number, number];
  /** The board's size, m; the rules' 1.55 x 0.25 when absent. */
  board?: { length: number; width: number };
}

export interface HalfpipeGrab {
  hand: 'front' | 'rear';
  /** The forearm: left or right. */
  side: 'left' | 'right';
  zone: BoardZone;
  name: GrabName;
  /** When it began (s) and how long it was held (s). */
  start: number;
  holdTime: number;
}

export interface HalfpipeVerdict extends Verdict {
  takeoffTime: number;
  /** Null when the record ends in the air. */
  touchdownTime: number | null;
  airtime: number;
  /** The board centre's highest height above the coping, m. */
  amplitude: number;
  /** The wall it took off from. */
  wall: Side;
  /** The spin rounded to the nearest multiple of 180, degrees (unsigned), and the exact signed yaw
   *  about +Y (positive counter-clockwise seen from above). */
  spinDeg: number;
  spinExactDeg: number;
  direction: Side;
  /** A spin against the wall's direction. */
  alleyOop: boolean;
  grab: HalfpipeGrab | null;
  /** Null when the record ends in the air, or less than the landing window after touchdown with
   *  nothing wrong yet (not yet judged). */
  landing: HalfpipeLanding | null;
  /** The edge the board tipped over before a fall; null otherwise. */
  caughtEdge: 'toe' | 'heel' | null;
  /** The board's roll about its long axis from touchdown to the fall's first sign (or the window's
   *  end), degrees, positive toe edge down; null in the air. */
  landingRollDeg: number | null;
  touchdownMisalignmentDeg: number | null;
}

export const HALFPIPE_RULES = {
  /** The board clear of the snow at least this long, s. */
  minAir: 0.3,
  /** The board's normal across the pipe at take-off, at least (sin 30°). */
  wallLean: 0.5,
  /** A hand within this of a zone, m. */
  reach: 0.12,
  /** The edges' zone: |local x| below this (between the bindings), m. */
  bindings: 0.25,
  /** The nose and tail zones: |local x| beyond this, m. */
  noseFrom: 0.55,
  boardLength: 1.55,
  boardWidth: 0.25,
  /** The hand's point in the forearm's frame. */
  hand: [0, -0.17, 0] as V3,
  landingWindow: 1,
  upright: 50,
  /** Riding away is never upside down: with the board off the snow in the window, the torso's up
   *  axis stays within this many degrees of world up (a rider tumbling off the wall with his board
   *  touches nothing else and stays square to his board, but is no ride; a new jump stays upright). */
  tumble: 90,
  edgeRoll: 20,
  /** The long axis's horizontal length below which it has no yaw (within ~78° of vertical). */
  yawless: 0.2,
} as const;

const DEG = 180 / Math.PI;
const UP: V3 = [0, 1, 0];

export const GRAB_TOKENS: Record<GrabName, string> = {
  indy: 'indy', 'frontside grab': 'frontside-grab', mute: 'mute', melon: 'melon', stalefish: 'stalefish',
  'nose grab': 'nose-grab', 'tail grab': 'tail-grab',
};

/** The grab's name for a hand on a zone, in a hit of that direction. */
export function grabName(hand: 'front' | 'rear', zone: BoardZone, direction: Side): GrabName {
  if (zone === 'nose') return 'nose grab';
  if (zone === 'tail') return 'tail grab';
  if (zone === 'toe') return hand === 'front' ? 'mute' : direction === 'backside' ? 'indy' : 'frontside grab';
  return hand === 'front' ? 'melon' : 'stalefish';
}

/** The code: "bs360", "bs360-indy", "fs0-mute". */
export function halfpipeCode(direction: Side, spinDeg: number, grab: GrabName | null): string {
  return `${direction === 'backside' ? 'bs' : 'fs'}${spinDeg}${grab ? `-${GRAB_TOKENS[grab]}` : ''}`;
}

/** The name: "backside 360 indy", "frontside mute", "backside straight air", "frontside 180 grab". */
export function halfpipeName(direction: Side, spinDeg: number, grab: GrabName | null): string {
  const g = grab === 'frontside grab' && direction === 'frontside' ? 'grab' : grab;
  if (spinDeg === 0) return `${direction} ${g ?? 'straight air'}`;
  return `${direction} ${spinDeg}${g ? ` ${g}` : ''}`;
}

/** A code read back; undefined when it is not one. */
export function parseHalfpipeCode(code: string): { direction: Side; spinDeg: number; grab: GrabName | null } | undefined {
  const m = /^(bs|fs)(\d+)(?:-([a-z-]+))?$/.exec(code);
  if (!m || Number(m[2]) % 180 !== 0) return undefined;
  const grab = m[3] === undefined ? null : (Object.keys(GRAB_TOKENS) as GrabName[]).find((g) => GRAB_TOKENS[g] === m[3]);
  if (grab === undefined) return undefined;
  const direction: Side = m[1] === 'bs' ? 'backside' : 'frontside';
  // An indy is backside only, a frontside grab frontside only.
  if ((grab === 'indy' && direction !== 'backside') || (grab === 'frontside grab' && direction !== 'frontside')) return undefined;
  return { direction, spinDeg: Number(m[2]), grab };
}

/** What a verdict must show for a preset of the paper's four stunts. `grab` absent: not checked;
 *  'any': some grab; a hand and zone: that grab (its name then depends on the direction). */
export interface HalfpipeStunt {
  title: string;
  spinDeg: number;
  /** Checked only when set (a hit without spin takes the wall's direction). */
  direction?: Side;
  grab?: 'any' | { hand: 'front' | 'rear'; zone: BoardZone };
}

export const HALFPIPE_STUNTS: Record<'back-360' | 'back-360-grab' | 'front-grab' | 'back-grab', HalfpipeStunt> = {
  'back-360': { title: 'back 360', spinDeg: 360, direction: 'backside' },
  'back-360-grab': { title: 'back 360 with a grab', spinDeg: 360, direction: 'backside', grab: 'any' },
  /** The palette's "grab front": the rear hand on the toe edge between the bindings (indy / frontside grab). */
  'front-grab': { title: 'front grab', spinDeg: 0, grab: { hand: 'rear', zone: 'toe' } },
  /** The palette's "grab back": the front hand on the heel edge (melon). */
  'back-grab': { title: 'back grab', spinDeg: 0, grab: { hand: 'front', zone: 'heel' } },
};

/** Whether a verdict shows a stunt. */
export function showsStunt(v: HalfpipeVerdict, stunt: HalfpipeStunt): boolean {
  if (v.spinDeg !== stunt.spinDeg) return false;
  if (stunt.direction && v.direction !== stunt.direction) return false;
  if (stunt.grab === 'any') return v.grab !== null;
  if (stunt.grab) return v.grab !== null && v.grab.hand === stunt.grab.hand && v.grab.zone === stunt.grab.zone;
  return true;
}

/** The angle between the board's long axis and its velocity, both projected onto the plane
 *  perpendicular to `normal` (world up by default: the horizontal plane), folded into 0..90° so
 *  that riding fakie counts as aligned. 0 when either has no part in that plane. */
export function landingMisalignmentDeg(axis: V3, velocity: V3, normal: V3 = UP): number {
  const n = unit(normal) ?? UP;
  const a = unit(reject(axis, n)), v = unit(reject(velocity, n));
  if (!a || !v) return 0;
  const deg = angleBetween(a, v) * DEG;
  return deg > 90 ? 180 - deg : deg;
}

export function judgeHalfpipe(samples: RecordSample[], info: HalfpipeInfo): HalfpipeVerdict | null {
  const R = HALFPIPE_RULES;
  const B = info.body;
  const boardBit = (k: number) => ((samples[k].touching >>> B.board) & 1) === 1;
  const at = (b: number) => b * SAMPLE_STRIDE + 3;
  const pos = (k: number, b: number): V3 => {
    const p = samples[k].bodies;
    return [p[b * SAMPLE_STRIDE], p[b * SAMPLE_STRIDE + 1], p[b * SAMPLE_STRIDE + 2]];
  };
  const quat = (k: number, b: number) => Array.from(samples[k].bodies.subarray(at(b), at(b) + 4));
  const inWorld = (k: number, b: number, v: V3) => rotate(samples[k].bodies, at(b), v);
  const boardNormal = (k: number) => inWorld(k, B.board, UP);
  const longAxis = (k: number) => inWorld(k, B.board, [1, 0, 0]);
  const height = (k: number) => {
    const p = pos(k, B.board);
    return p[1] - info.copingY(p[0], p[2]);
  };
  const dh = unit([info.downhill[0], 0, info.downhill[2]]) ?? [1, 0, 0];
  // Looking downhill with up above: left = up x downhill.
  const left: V3 = [dh[2], 0, -dh[0]];

  // The hit: the board's airborne phases in turn, the first that qualifies.
  let takeoff = -1, touchdown: number | null = null, wallLean = 0;
  for (let k = 1; k < samples.length && takeoff < 0; k++) {
    if (boardBit(k) || !boardBit(k - 1)) continue;
    let end = k;
    while (end < samples.length && !boardBit(end)) end++;
    const last = end < samples.length ? end : samples.length - 1;
    const lean = dot(boardNormal(k - 1), left);
    let above = false;
    for (let j = k - 1; j <= last && !above; j++) above = height(j) > 0;
    if (samples[last].t - samples[k - 1].t >= R.minAir - 1e-9 && Math.abs(lean) >= R.wallLean && above) {
      takeoff = k - 1;
      touchdown = end < samples.length ? end : null;
      wallLean = lean;
    }
    k = end;
  }
  if (takeoff < 0) return null;
  const last = touchdown ?? samples.length - 1;
  const regular = info.stance === 'regular';
  // The normal pointing left: the rider is on the right wall; regular riders face the right wall.
  const wall: Side = (wallLean > 0) === regular ? 'frontside' : 'backside';

  // Spin: the long axis's yaw about +Y, unwrapped.
  let yaw = 0, prev: number | null = null;
  for (let k = takeoff; k <= last; k++) {
    const a = longAxis(k);
    if (Math.hypot(a[0], a[2]) < R.yawless) continue;
    const y = Math.atan2(-a[2], a[0]);
    if (prev !== null) yaw += wrapAngle(y - prev);
    prev = y;
  }
  const spinExactDeg = yaw * DEG;
  const spinDeg = Math.round(Math.abs(spinExactDeg) / 180) * 180;
  const direction: Side = spinDeg === 0 ? wall : (spinExactDeg < 0) === regular ? 'backside' : 'frontside';

  // Amplitude.
  let amplitude = -Infinity;
  for (let k = takeoff; k <= last; k++) amplitude = Math.max(amplitude, height(k));

  // Grabs, in the air.
  const grab = longestGrab(samples, B, info.stance, takeoff + 1, touchdown ?? samples.length, direction, info.board);

  // Landing.
  let landing: HalfpipeLanding | null = null, caughtEdge: 'toe' | 'heel' | null = null;
  let landingRollDeg: number | null = null, misalignment: number | null = null;
  if (touchdown !== null) {
    const td = touchdown;
    const p1 = pos(td, B.board), p0 = pos(td - 1, B.board);
    const velocity: V3 = [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]];
    misalignment = landingMisalignmentDeg(longAxis(td), velocity, boardNormal(td));
    const read = boardLanding(samples, B, td);
    landing = read.landing;
    let roll = 0;
    for (let j = td + 1; j <= read.end; j++) roll += twistBetween(quat(j - 1, B.board), quat(j, B.board), longAxis(j - 1), longAxis(j));
    landingRollDeg = roll * DEG;
    if (landing === 'fall' && Math.abs(landingRollDeg) >= R.edgeRoll) caughtEdge = landingRollDeg > 0 ? 'toe' : 'heel';
  }

  const airtime = samples[last].t - samples[takeoff].t;
  const g = grab as HalfpipeGrab | null;
  const code = halfpipeCode(direction, spinDeg, g?.name ?? null);
  const name = halfpipeName(direction, spinDeg, g?.name ?? null);
  const alleyOop = spinDeg > 0 && direction !== wall;
  const summary = [
    `${code} (${alleyOop ? 'alley-oop ' : ''}${name})`,
    `${amplitude.toFixed(2)} m above the coping`,
    `${airtime.toFixed(2)} s in the air`,
    ...(g ? [`${g.name} held ${g.holdTime.toFixed(2)} s`] : []),
    landing === null ? (touchdown === null ? 'still in the air' : 'down too late to judge the landing') : landing === 'fall' && caughtEdge ? `fall over the ${caughtEdge} edge` : landing,
  ].join(', ');
  return {
    code, name, summary,
    takeoffTime: samples[takeoff].t, touchdownTime: touchdown === null ? null : samples[touchdown].t,
    airtime, amplitude, wall, spinDeg, spinExactDeg, direction, alleyOop, grab: g,
    landing, caughtEdge, landingRollDeg, touchdownMisalignmentDeg: misalignment,
  };
}

/** The bodies a board landing is read from. */
export type LandingBodies = Pick<HalfpipeBodies, 'board' | 'torso' | 'forearmL' | 'forearmR' | 'upperArmL' | 'upperArmR'>;

/**
 * The second after the touchdown at sample `td`, as the half-pipe and the ride judges read it: only
 * the board touching and the torso within HALFPIPE_RULES.upright of the board's normal, riding away;
 * an arm touching too, hand drag; any other body touching, the torso past that, or the torso upside
 * down with the board off the snow (a tumble), fall. Null when the record ends before the second
 * has passed with nothing wrong yet: a touchdown on a run's last sample is not a ride-away.
 * `end`: the sample where it went wrong, else the window's last sample.
 */
export function boardLanding(samples: RecordSample[], B: LandingBodies, td: number): { landing: HalfpipeLanding | null; end: number } {
  const R = HALFPIPE_RULES;
  const up = (k: number, b: number) => rotate(samples[k].bodies, b * SAMPLE_STRIDE + 3, UP);
  const arms = [B.forearmL, B.forearmR, B.upperArmL, B.upperArmR].reduce((m, a) => m | (1 << a), 0);
  let armTouch = false, k = td;
  for (; k < samples.length && samples[k].t <= samples[td].t + R.landingWindow + 1e-9; k++) {
    const others = samples[k].touching & ~(1 << B.board);
    const offSnow = ((samples[k].touching >>> B.board) & 1) === 0;
    const torsoUp = up(k, B.torso);
    if ((others & ~arms) !== 0 || angleBetween(torsoUp, up(k, B.board)) * DEG > R.upright
      || (offSnow && angleBetween(torsoUp, UP) * DEG > R.tumble)) return { landing: 'fall', end: k };
    if (others & arms) armTouch = true;
  }
  const windowSeen = samples[samples.length - 1].t >= samples[td].t + R.landingWindow - 1e-9;
  return { landing: !windowSeen ? null : armTouch ? 'hand drag' : 'riding away', end: k - 1 };
}

function reject(v: V3, n: V3): V3 {
  const d = dot(v, n);
  return [v[0] - d * n[0], v[1] - d * n[1], v[2] - d * n[2]];
}

function unit(v: V3): V3 | null {
  const l = Math.hypot(v[0], v[1], v[2]);
  return l > 1e-9 ? [v[0] / l, v[1] / l, v[2] / l] : null;
}

/**
 * The longest unbroken grab (one hand held in one zone of the board) in samples [from, to): the
 * hand (front or rear for the stance), the zone, the grab's name for the spin's direction, when it
 * began and how long it was held; null when no hand came within reach. The half-pipe's and the
 * ride's judges both read grabs with it.
 */
export function longestGrab(
  samples: RecordSample[], B: { board: number; forearmL: number; forearmR: number }, stance: Stance,
  from: number, to: number, direction: Side, board?: { length: number; width: number },
): HalfpipeGrab | null {
  const R = HALFPIPE_RULES;
  const regular = stance === 'regular';
  const at = (b: number) => b * SAMPLE_STRIDE + 3;
  const halfL = (board?.length ?? R.boardLength) / 2, halfW = (board?.width ?? R.boardWidth) / 2;
  const noseSign = regular ? 1 : -1;
  const zoneDistance = (p: V3, zone: BoardZone): number => {
    if (zone === 'toe' || zone === 'heel') {
      const z = zone === 'toe' ? halfW : -halfW;
      return Math.hypot(Math.max(0, Math.abs(p[0]) - R.bindings), p[1], p[2] - z);
    }
    const s = zone === 'nose' ? noseSign : -noseSign;
    const x = s * p[0];
    const dx = x < R.noseFrom ? R.noseFrom - x : x > halfL ? x - halfL : 0;
    return Math.hypot(dx, p[1], Math.max(0, Math.abs(p[2]) - halfW));
  };
  const hands = [
    { side: 'left' as const, forearm: B.forearmL, hand: (regular ? 'front' : 'rear') as 'front' | 'rear' },
    { side: 'right' as const, forearm: B.forearmR, hand: (regular ? 'rear' : 'front') as 'front' | 'rear' },
  ];
  const zones: BoardZone[] = ['toe', 'heel', 'nose', 'tail'];
  let grab: HalfpipeGrab | null = null;
  for (const h of hands) {
    let run: { zone: BoardZone; start: number; hold: number } | null = null;
    const close = () => {
      if (run && (!grab || run.hold > grab.holdTime + 1e-9))
        grab = { hand: h.hand, side: h.side, zone: run.zone, name: grabName(h.hand, run.zone, direction), start: run.start, holdTime: run.hold };
      run = null;
    };
    for (let k = from; k < to; k++) {
      const b = samples[k].bodies;
      const f = at(h.forearm) - 3, q = at(B.board) - 3;
      const off = rotate(b, at(h.forearm), R.hand);
      const handWorld: V3 = [b[f] + off[0] - b[q], b[f + 1] + off[1] - b[q + 1], b[f + 2] + off[2] - b[q + 2]];
      const local = rotateInverse(b, at(B.board), handWorld);
      let zone: BoardZone | null = null, best: number = R.reach;
      for (const z of zones) {
        const d = zoneDistance(local, z);
        if (d <= best) [zone, best] = [z, d];
      }
      const dt = (k + 1 < samples.length ? samples[k + 1].t : samples[k].t + (samples[k].t - samples[k - 1].t)) - samples[k].t;
      if (run && run.zone !== zone) close();
      if (zone) {
        if (!run) run = { zone, start: samples[k].t, hold: 0 };
        run.hold += dt;
      }
    }
    close();
  }
  return grab;
}
