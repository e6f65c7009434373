// What the physics overlays draw, from a recorded run: every 10 ms the centre of mass and the
// whole body's angular momentum about it, poses every 50 ms for onion skins, and the flights (the
// stretches of at least FLIGHT_MIN_S touching nothing and above any water, after a contact) with the centre of mass's
// position and velocity as each began, for its ballistic parabola. Velocities are central
// differences of the recorded poses (one per step). Sport-neutral: masses and inertias only.
import type { SceneBundle } from '../model/bundle';
import type { RunRecord } from '../sim/runRecord';
import { momentumOf } from './flightAudit';
import type { V3 } from './geometry';

const EVERY_S = 0.01;
const POSE_EVERY_S = 0.05;
const FLIGHT_MIN_S = 0.25;

export interface Flight {
  /** Seconds: the first step touching nothing, and the last. */
  start: number;
  end: number;
  /** The centre of mass's position and velocity at `start`. */
  p: V3;
  v: V3;
}

export interface OverlayTrack {
  /** Seconds between samples of com and momentum. */
  every: number;
  /** Per sample: the centre of mass (x y z). */
  com: Float32Array;
  /** Per sample: the angular momentum about the centre of mass (kg m²/s). */
  momentum: Float32Array;
  /** Bodies per pose. */
  bodies: number;
  /** Seconds between poses; per pose, 7 floats per body (as frames). */
  poseEvery: number;
  poses: Float32Array;
  flights: Flight[];
  /** m/s², along y. */
  gravity: number;
}

export function overlayTrack(bundle: SceneBundle, record: RunRecord): OverlayTrack {
  const { character } = bundle;
  const n = record.bodyCount, dt = record.dt, stride = record.stride;
  const every = Math.max(1, Math.round(EVERY_S / dt));
  const poseEvery = Math.max(1, Math.round(POSE_EVERY_S / dt));
  const samples = Math.floor(record.steps / every) + 1;
  const com = new Float32Array(3 * samples), momentum = new Float32Array(3 * samples);
  const state = new Float64Array(13 * n);
  const stateAt = (k: number) => {
    const a = Math.max(0, k - 1), b = Math.min(record.steps, k + 1);
    const p = record.pose(k), pa = record.pose(a), pb = record.pose(b);
    const h = (b - a) * dt;
    for (let i = 0; i < n; i++) {
      const o = i * stride, s = i * 13;
      for (let c = 0; c < 7; c++) state[s + c] = p[o + c];
      for (let c = 0; c < 3; c++) state[s + 7 + c] = h > 0 ? (pb[o + c] - pa[o + c]) / h : 0;
      // ω from the turn between the neighbouring poses: dq = qb conj(qa), ω ≈ 2 vec(dq) / h.
      const [ax, ay, az, aw] = [pa[o + 3], pa[o + 4], pa[o + 5], pa[o + 6]];
      const [bx, by, bz, bw] = [pb[o + 3], pb[o + 4], pb[o + 5], pb[o + 6]];
      let dx = bw * -ax + bx * aw + by * -az - bz * -ay;
      let dy = bw * -ay - bx * -az + by * aw + bz * -ax;
      let dz = bw * -az + bx * -ay - by * -ax + bz * aw;
      const dw = bw * aw - bx * -ax - by * -ay - bz * -az;
      if (dw < 0) { dx = -dx; dy = -dy; dz = -dz; }
      state[s + 10] = h > 0 ? (2 * dx) / h : 0;
      state[s + 11] = h > 0 ? (2 * dy) / h : 0;
      state[s + 12] = h > 0 ? (2 * dz) / h : 0;
    }
    return momentumOf(character, state);
  };
  for (let j = 0; j < samples; j++) {
    const m = stateAt(j * every);
    com.set(m.com, 3 * j);
    momentum.set(m.L, 3 * j);
  }
  const poseCount = Math.floor(record.steps / poseEvery) + 1;
  const poses = new Float32Array(poseCount * n * 7);
  for (let j = 0; j < poseCount; j++) {
    const p = record.pose(j * poseEvery);
    for (let i = 0; i < n; i++) for (let c = 0; c < 7; c++) poses[(j * n + i) * 7 + c] = p[i * stride + c];
  }
  const flights: Flight[] = [];
  const minSteps = Math.round(FLIGHT_MIN_S / dt);
  let touched = false, from = -1;
  const close = (last: number) => {
    if (from > 0 && last - from + 1 >= minSteps) {
      // One step in, so the central difference spans free flight only (not the last push).
      const m = stateAt(from + 1);
      flights.push({ start: (from + 1) * dt, end: last * dt, p: m.com, v: m.vcom });
    }
    from = -1;
  };
  // In the air: touching nothing, and (where there is water) every body centre above it.
  const surface = bundle.scene.water?.surfaceY ?? -Infinity;
  const dry = (k: number) => {
    const p = record.pose(k);
    for (let i = 0; i < n; i++) if (p[i * stride + 1] < surface) return false;
    return true;
  };
  for (let k = 1; k <= record.steps; k++) {
    const free = record.touching(k) === 0 && dry(k);
    if (free && from < 0 && touched) from = k;
    else if (!free) {
      if (from >= 0) close(k - 1);
      touched = true;
    }
  }
  if (from >= 0) close(record.steps);
  return { every: every * dt, com, momentum, bodies: n, poseEvery: poseEvery * dt, poses, flights, gravity: bundle.scene.physics.gravity };
}
