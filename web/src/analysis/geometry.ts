// Small vector and shape geometry for analysing trajectories in TypeScript, independent of the
// C++ core (so the tests that use it check the core against a second computation).
// Quaternions are (x, y, z, w), as in frames and trajectories.

export type V3 = [number, number, number];

export const add = (a: V3, b: V3): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a: V3, s: number): V3 => [a[0] * s, a[1] * s, a[2] * s];
export const dot = (a: V3, b: V3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const norm = (a: V3): number => Math.hypot(a[0], a[1], a[2]);

/** The angle between two vectors, radians. */
export function angleBetween(a: V3, b: V3): number {
  const c = dot(a, b) / (norm(a) * norm(b));
  return Math.acos(Math.max(-1, Math.min(1, c)));
}

/** v rotated by the unit quaternion q = (x, y, z, w) stored at q[at..at+3]. */
export function rotate(q: ArrayLike<number>, at: number, v: V3): V3 {
  const x = q[at], y = q[at + 1], z = q[at + 2], w = q[at + 3];
  const tx = 2 * (y * v[2] - z * v[1]), ty = 2 * (z * v[0] - x * v[2]), tz = 2 * (x * v[1] - y * v[0]);
  return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
}

/** v rotated by the inverse of q. */
export function rotateInverse(q: ArrayLike<number>, at: number, v: V3): V3 {
  return rotate([-q[at], -q[at + 1], -q[at + 2], q[at + 3]], 0, v);
}

/** The closest points' distance between segments [p0, p1] and [q0, q1] (Ericson, Real-Time Collision Detection 5.1.9). */
export function segmentDistance(p0: V3, p1: V3, q0: V3, q1: V3): number {
  const d1 = sub(p1, p0), d2 = sub(q1, q0), r = sub(p0, q0);
  const a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  const eps = 1e-12;
  let s: number, t: number;
  if (a <= eps && e <= eps) return norm(r);
  if (a <= eps) {
    s = 0;
    t = clamp01(f / e);
  } else {
    const c = dot(d1, r);
    if (e <= eps) {
      t = 0;
      s = clamp01(-c / a);
    } else {
      const b = dot(d1, d2), denom = a * e - b * b;
      s = denom > eps ? clamp01((b * f - c * e) / denom) : 0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = clamp01(-c / a);
      } else if (t > 1) {
        t = 1;
        s = clamp01((b - c) / a);
      }
    }
  }
  return norm(sub(add(p0, scale(d1, s)), add(q0, scale(d2, t))));
}

/** Signed distance from a point (in the box's frame) to a box centred at the origin with half sides h. */
export function boxSignedDistance(p: V3, h: V3): number {
  const qx = Math.abs(p[0]) - h[0], qy = Math.abs(p[1]) - h[1], qz = Math.abs(p[2]) - h[2];
  const outside = Math.hypot(Math.max(qx, 0), Math.max(qy, 0), Math.max(qz, 0));
  return outside + Math.min(Math.max(qx, qy, qz), 0);
}

/**
 * Least signed distance from a segment (in the box's frame) to a box: the signed distance to a
 * convex set is convex along a line, so a golden-section search finds the minimum.
 */
export function segmentBoxSignedDistance(a: V3, b: V3, h: V3): number {
  const at = (t: number) => boxSignedDistance(add(a, scale(sub(b, a), t)), h);
  const g = (Math.sqrt(5) - 1) / 2;
  let lo = 0, hi = 1;
  let x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  let f1 = at(x1), f2 = at(x2);
  for (let i = 0; i < 60; i++) {
    if (f1 < f2) {
      hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = at(x1);
    } else {
      lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = at(x2);
    }
  }
  return Math.min(at(0), at(1), f1, f2);
}

function clamp01(v: number): number {
  return v < 0 ? 0 : v > 1 ? 1 : v;
}

/** An angle step brought into (-pi, pi]: the turn between two samples of an unwrapped angle. */
export function wrapAngle(d: number): number {
  return d > Math.PI ? d - 2 * Math.PI : d <= -Math.PI ? d + 2 * Math.PI : d;
}

/** The rotation from orientation q0 to q1 (x, y, z, w), projected on the mean of the body's long
 *  axes a0 and a1 at the two poses (radians, signed): the twist turned between two samples. */
export function twistBetween(q0: number[], q1: number[], a0: V3, a1: V3): number {
  const [x1, y1, z1, w1] = q1, [x0, y0, z0, w0] = [-q0[0], -q0[1], -q0[2], q0[3]];
  let rw = w1 * w0 - x1 * x0 - y1 * y0 - z1 * z0;
  let rx = w1 * x0 + x1 * w0 + y1 * z0 - z1 * y0;
  let ry = w1 * y0 - x1 * z0 + y1 * w0 + z1 * x0;
  let rz = w1 * z0 + x1 * y0 - y1 * x0 + z1 * w0;
  if (rw < 0) [rw, rx, ry, rz] = [-rw, -rx, -ry, -rz];
  const s = Math.hypot(rx, ry, rz);
  if (s < 1e-12) return 0;
  const angle = 2 * Math.atan2(s, rw);
  const mid: V3 = [a0[0] + a1[0], a0[1] + a1[1], a0[2] + a1[2]];
  const len = Math.hypot(...mid);
  return len > 0 ? (angle * dot([rx / s, ry / s, rz / s], mid)) / len : 0;
}
