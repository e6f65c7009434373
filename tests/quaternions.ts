// Quaternion helpers for the judges' synthetic records ([x, y, z, w], as the frames hold them);
// rotation itself is analysis/geometry's.
import { add, rotate, type V3 } from '../web/src/analysis/geometry';

export type { V3 };
export type Q = [number, number, number, number];

export const axisAngle = (axis: V3, a: number): Q => [axis[0] * Math.sin(a / 2), axis[1] * Math.sin(a / 2), axis[2] * Math.sin(a / 2), Math.cos(a / 2)];

export function mul(a: Q, b: Q): Q {
  const [ax, ay, az, aw] = a, [bx, by, bz, bw] = b;
  return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz];
}

export const rot = (q: Q, v: V3): V3 => rotate(q, 0, v);
export const plus = add;
