// The ride judge: the gamepad snowboarder's whole run (Zhao & van de Panne 2005, section 4) read
// from the recorded poses and contacts alone, on the judges' 10 ms samples (sports/record.ts).
// Pure: the scene's adapter (rideInfo) hands it the body indices, the stance and the course.
//
// - Gates: the pelvis's path in x-z, sample to sample. The gate watched is the next one in order;
//   crossing its line (extended) from the uphill side passes it between the poles and misses it
//   outside them. Passing a later gate between its poles skips the ones before it (missed too).
//   Downhill of a gate is the side the rider faces with its left pole on the left.
// - Jumps: a flight is a run of samples in which nothing touches the snow (the contact mask is
//   empty), from the last sample that touched (take-off) to the next one (touchdown), at least
//   0.3 s long. Height: the board centre's highest point above its take-off point. Spin, grab and
//   landing as the half-pipe judge reads them (halfpipe/halfpipeJudge.ts): the board's long axis's
//   yaw about world up, unwrapped; a hand within reach of a board zone; the second after
//   touchdown. Named and coded as the half-pipe judge names hits ("backside 360 indy", "bs360-indy");
//   with no wall here, a straight air (spin rounding to 0) takes the way it turned, however little.
// - The fall: the first sample after the first second in which a body other than the board
//   touched the snow (a hand dragged on the snow counts too).
// - Speed: the pelvis's displacement over the last 0.1 s (10 samples); distance: the pelvis's path.
//
// The same RideTracker, fed one sample at a time, gives the verdict and the live readout
// (liveReadout.ts), so the HUD and the verdict agree by construction.
import type { SceneBundle } from '../../model/bundle';
import { wrapAngle } from '../../analysis/geometry';
import { sampleRecord, SAMPLE_STRIDE, type RecordSample, type RunRecord } from '../record';
import type { Verdict } from '../sport';
import {
  boardLanding, HALFPIPE_RULES, halfpipeCode, halfpipeName, longestGrab,
  type HalfpipeGrab, type HalfpipeLanding, type Side, type Stance,
} from '../halfpipe/halfpipeJudge';

export interface RideBodies {
  board: number;
  pelvis: number;
  torso: number;
  forearmL: number;
  forearmR: number;
  upperArmL: number;
  upperArmR: number;
}

export interface Gate {
  left: [number, number, number];
  right: [number, number, number];
}

export interface RideInfo {
  body: RideBodies;
  stance: Stance;
  /** The course's gates in order; null without a course. */
  gates: readonly Gate[] | null;
  /** Body names by index (the fall's body). */
  names: readonly string[];
}

/** A gate's result; null while not reached. Skipped: a later gate was passed first. */
export interface RideGate {
  result: 'passed' | 'missed' | 'skipped' | null;
  /** When it was crossed (skipped: when the later gate was). */
  t: number | null;
}

/** A flight as the tracker sees it: sample indices and what it measures as it goes. */
export interface RideFlight {
  takeoff: number;
  /** Null when the record ends in the air. */
  touchdown: number | null;
  takeoffTime: number;
  airtime: number;
  /** The board centre's highest point above its take-off point, m. */
  height: number;
  /** Signed yaw about +Y, degrees (positive counter-clockwise seen from above). */
  spinExactDeg: number;
}

export interface RideJump {
  takeoffTime: number;
  touchdownTime: number | null;
  airtime: number;
  height: number;
  /** Rounded to the nearest 180, unsigned. */
  spinDeg: number;
  spinExactDeg: number;
  direction: Side;
  grab: HalfpipeGrab | null;
  /** Null when the record ends in the air. */
  landing: HalfpipeLanding | null;
  code: string;
  name: string;
}

export interface RideVerdict extends Verdict {
  /** Null without a course. */
  gates: RideGate[] | null;
  gatesPassed: number;
  /** Missed and skipped. */
  gatesMissed: number;
  jumps: RideJump[];
  /** The best jump's index (the code's), null without jumps. */
  best: number | null;
  /** The first fall: its time, the body on the snow, the distance ridden until then (m). */
  fall: { t: number; body: string; distance: number } | null;
  /** The run's time, s; top speed, m/s; distance, m. */
  time: number;
  topSpeed: number;
  distance: number;
}

export const RIDE_RULES = {
  minAir: HALFPIPE_RULES.minAir,
  /** Contacts before this are the start settling, not a fall, s. */
  fallAfter: 1,
  /** Samples in the speed's window (0.1 s of 10 ms samples). */
  speedWindow: 10,
} as const;

const DEG = 180 / Math.PI;

/** The run read one sample at a time, allocation-free but for a flight's record when one ends. */
export class RideTracker {
  readonly gates: RideGate[];
  passed = 0;
  missed = 0;
  /** The flights that ended, in order. */
  readonly flights: RideFlight[] = [];
  /** The first fall: its time, the lowest body that touched, the distance ridden until then. */
  fall: { t: number; body: number; distance: number } | null = null;
  time = 0;
  speed = 0;
  topSpeed = 0;
  distance = 0;
  /** In the air now (since a sample that touched), for `airTime` s, turned `airSpin` rad. */
  airborne = false;
  airTime = 0;
  airSpin = 0;
  private airHeight = 0;
  private airFrom = 0;
  private airT0 = 0;
  private takeoffY = 0;
  private yawPrev = NaN;
  private n = 0;
  private next = 0;
  private last = { x: 0, y: 0, z: 0, t: 0, boardY: 0, yaw: NaN, touching: 0 };
  /** The pelvis's last speedWindow + 1 positions and times, a ring. */
  private readonly ring = new Float64Array((RIDE_RULES.speedWindow + 1) * 4);
  /** Per gate: left pole x, z, and right less left x, z. */
  private readonly line: Float64Array;

  constructor(private readonly info: RideInfo) {
    const gates = info.gates ?? [];
    this.gates = gates.map(() => ({ result: null, t: null }));
    this.line = new Float64Array(gates.flatMap((g) => [g.left[0], g.left[2], g.right[0] - g.left[0], g.right[2] - g.left[2]]));
  }

  get samples(): number {
    return this.n;
  }

  reset(): void {
    for (const g of this.gates) [g.result, g.t] = [null, null];
    this.passed = this.missed = this.next = this.n = 0;
    this.flights.length = 0;
    this.fall = null;
    this.time = this.speed = this.topSpeed = this.distance = 0;
    this.airborne = false;
    this.airTime = this.airSpin = 0;
  }

  /** The flight in progress when it is long enough to be one (the record ending in the air). */
  openFlight(): RideFlight | null {
    if (!this.airborne || this.airTime < RIDE_RULES.minAir - 1e-9) return null;
    return { takeoff: this.airFrom, touchdown: null, takeoffTime: this.airT0, airtime: this.airTime, height: this.airHeight, spinExactDeg: this.airSpin * DEG };
  }

  /** One sample: the pose (per body position then quaternion, `stride` apart), the bodies that
   *  touched since the last sample, its time. */
  push(pose: ArrayLike<number>, stride: number, touching: number, t: number): void {
    const B = this.info.body, last = this.last;
    const x = pose[B.pelvis * stride], y = pose[B.pelvis * stride + 1], z = pose[B.pelvis * stride + 2];
    const boardY = pose[B.board * stride + 1];
    // The board's long axis (local X) in the world, its horizontal part: the half-pipe judge's yaw.
    const q = B.board * stride + 3;
    const qx = pose[q], qy = pose[q + 1], qz = pose[q + 2], qw = pose[q + 3];
    const ax = 1 - 2 * (qy * qy + qz * qz), az = 2 * (qx * qz - qw * qy);
    const yaw = Math.hypot(ax, az) < HALFPIPE_RULES.yawless ? NaN : Math.atan2(-az, ax);

    if (this.n > 0) {
      this.distance += Math.hypot(x - last.x, y - last.y, z - last.z);
      this.crossGates(last.x, last.z, x, z, last.t, t);
    }
    const W = RIDE_RULES.speedWindow, ring = this.ring;
    const at = (this.n % (W + 1)) * 4, from = this.n >= W ? ((this.n - W) % (W + 1)) * 4 : 0;
    ring[at] = x;
    ring[at + 1] = y;
    ring[at + 2] = z;
    ring[at + 3] = t;
    const span = t - ring[from + 3];
    this.speed = span > 0 ? Math.hypot(x - ring[from], y - ring[from + 1], z - ring[from + 2]) / span : 0;
    this.topSpeed = Math.max(this.topSpeed, this.speed);

    if (touching === 0 && !this.airborne && this.n > 0 && last.touching !== 0) {
      // Take-off: the last sample that touched.
      this.airborne = true;
      this.airFrom = this.n - 1;
      this.airT0 = last.t;
      this.takeoffY = last.boardY;
      this.yawPrev = last.yaw;
      this.airSpin = this.airHeight = 0;
    }
    if (this.airborne) {
      if (!Number.isNaN(yaw)) {
        if (!Number.isNaN(this.yawPrev)) this.airSpin += wrapAngle(yaw - this.yawPrev);
        this.yawPrev = yaw;
      }
      this.airHeight = Math.max(this.airHeight, boardY - this.takeoffY);
      this.airTime = t - this.airT0;
      if (touching !== 0) {
        this.airborne = false;
        if (this.airTime >= RIDE_RULES.minAir - 1e-9)
          this.flights.push({ takeoff: this.airFrom, touchdown: this.n, takeoffTime: this.airT0, airtime: this.airTime, height: this.airHeight, spinExactDeg: this.airSpin * DEG });
      }
    }

    const others = touching & ~(1 << B.board);
    if (!this.fall && t > RIDE_RULES.fallAfter && others !== 0) this.fall = { t, body: 31 - Math.clz32(others & -others), distance: this.distance }; // the lowest body
    last.x = x;
    last.y = y;
    last.z = z;
    last.t = t;
    last.boardY = boardY;
    last.yaw = yaw;
    last.touching = touching;
    this.time = t;
    this.n++;
  }

  /** The pelvis from (x0, z0) at t0 to (x1, z1) at t1 against the gates still ahead. */
  private crossGates(x0: number, z0: number, x1: number, z1: number, t0: number, t1: number): void {
    const L = this.line;
    for (let j = this.next; j < this.gates.length; j++) {
      const lx = L[4 * j], lz = L[4 * j + 1], dx = L[4 * j + 2], dz = L[4 * j + 3];
      // Signed distances (times the gate's width) on the downhill side: (dz, -dx) is downhill of
      // left to right.
      const s0 = (x0 - lx) * dz - (z0 - lz) * dx, s1 = (x1 - lx) * dz - (z1 - lz) * dx;
      if (!(s0 < 0 && s1 >= 0)) continue;
      const f = s0 / (s0 - s1);
      const u = ((x0 + f * (x1 - x0) - lx) * dx + (z0 + f * (z1 - z0) - lz) * dz) / (dx * dx + dz * dz);
      const inside = u >= 0 && u <= 1;
      if (j > this.next && !inside) continue; // a later gate's extended line: not yet watched
      const t = t0 + f * (t1 - t0);
      for (let i = this.next; i < j; i++) this.resolve(i, 'skipped', t);
      this.resolve(j, inside ? 'passed' : 'missed', t);
      this.next = j + 1;
    }
  }

  private resolve(i: number, result: 'passed' | 'missed' | 'skipped', t: number): void {
    [this.gates[i].result, this.gates[i].t] = [result, t];
    if (result === 'passed') this.passed++;
    else this.missed++;
  }
}

/** The ride judge's reading of a scene: the snowboarder's bodies, its stance, the course. */
export function rideInfo(bundle: SceneBundle): RideInfo {
  const c = bundle.character;
  const i = (name: string) => c.bodyIndex(name);
  return {
    body: { board: i('board'), pelvis: i('pelvis'), torso: i('torso'), forearmL: i('forearm_l'), forearmR: i('forearm_r'), upperArmL: i('upper_arm_l'), upperArmR: i('upper_arm_r') },
    stance: c.stance ?? 'regular',
    gates: bundle.scene.course?.gates ?? null,
    names: c.bodies.map((b) => b.name),
  };
}

export function judgeRideRecord(bundle: SceneBundle, record: RunRecord): RideVerdict | null {
  return judgeRide(sampleRecord(record), rideInfo(bundle));
}

export function judgeRide(samples: RecordSample[], info: RideInfo): RideVerdict | null {
  if (samples.length < 2) return null;
  const tracker = new RideTracker(info);
  for (const s of samples) tracker.push(s.bodies, SAMPLE_STRIDE, s.touching, s.t);
  const open = tracker.openFlight();
  const jumps = [...tracker.flights, ...(open ? [open] : [])].map((f) => jumpOf(samples, info, f));

  // The best trick: landed before not, then the bigger spin, grabbed before plain, the longer air.
  const rank = (j: RideJump) => [j.landing === 'riding away' || j.landing === 'hand drag' ? 1 : 0, j.spinDeg, j.grab ? 1 : 0, j.airtime];
  const better = (a: number[], b: number[]) => {
    const d = a.findIndex((v, i) => v !== b[i]);
    return d >= 0 && a[d] > b[d];
  };
  let best: number | null = null;
  for (let k = 0; k < jumps.length; k++) if (best === null || better(rank(jumps[k]), rank(jumps[best]))) best = k;
  const top = best === null ? null : jumps[best];
  const fall = tracker.fall && { t: tracker.fall.t, body: info.names[tracker.fall.body] ?? `body ${tracker.fall.body}`, distance: tracker.fall.distance };
  const gates = info.gates ? tracker.gates.map((g) => ({ ...g })) : null;
  const summary = [
    ...(gates ? [`${tracker.passed}/${gates.length} gates`] : []),
    jumps.length === 0 ? 'no jumps' : `${jumps.length} jump${jumps.length > 1 ? 's' : ''}: ${jumps.map((j) => `${j.code.replace('-', ' ')} ${j.airtime.toFixed(1)} s`).join(', ')}`,
  ].join(', ') + (fall ? `; fell at ${fall.t.toFixed(1)} s` : '');
  return {
    code: top?.code ?? 'ride', name: top?.name ?? 'ride', summary,
    gates, gatesPassed: tracker.passed, gatesMissed: tracker.missed,
    jumps, best, fall, time: tracker.time, topSpeed: tracker.topSpeed, distance: tracker.distance,
  };
}

/** A flight's spin, to the nearest 180°, and its direction for the stance: the half-pipe rule
 *  (regular: backside is clockwise from above, negative about +Y), a straight air taking its
 *  however small turn's; none at all reads as backside. */
export function spinOf(spinExactDeg: number, stance: Stance): { spinDeg: number; direction: Side } {
  const spinDeg = Math.round(Math.abs(spinExactDeg) / 180) * 180;
  const backsideTurn = stance === 'regular' ? -spinExactDeg : spinExactDeg;
  return { spinDeg, direction: backsideTurn >= 0 ? 'backside' : 'frontside' };
}

function jumpOf(samples: RecordSample[], info: RideInfo, f: RideFlight): RideJump {
  const { spinDeg, direction } = spinOf(f.spinExactDeg, info.stance);
  const airEnd = f.touchdown ?? samples.length;
  const grab = longestGrab(samples, info.body, info.stance, f.takeoff + 1, airEnd, direction);
  const landing = f.touchdown === null ? null : boardLanding(samples, info.body, f.touchdown).landing;
  return {
    takeoffTime: f.takeoffTime, touchdownTime: f.touchdown === null ? null : samples[f.touchdown].t,
    airtime: f.airtime, height: f.height, spinDeg, spinExactDeg: f.spinExactDeg, direction, grab, landing,
    code: halfpipeCode(direction, spinDeg, grab?.name ?? null), name: halfpipeName(direction, spinDeg, grab?.name ?? null),
  };
}

/**
 * How good a run is to race against (higher is better): the most gates passed, then the most
 * jumps landed (riding away or with a hand drag), then the farthest ridden before the first fall.
 * The page keeps the best run so far as the ghost when the rider rides again from an earlier point.
 */
export function rideRaceScore(v: RideVerdict): number {
  const landed = v.jumps.filter((j) => j.landing === 'riding away' || j.landing === 'hand drag').length;
  const ridden = Math.min(v.fall ? v.fall.distance : v.distance, 9999);
  return v.gatesPassed * 1e8 + landed * 1e4 + ridden;
}
