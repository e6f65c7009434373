// Where and how a run entered the scene's water, from its record, for the view to draw a splash:
// the step the first body centre went under, the centre of mass's speed then, the body axis's angle
// from vertical (either way up), and how far apart the bodies went through the surface. A clean
// entry goes in vertically through one hole; a flat one slaps a wide patch at once. Sport-neutral:
// it reads only the scene's water and the character's masses.
import type { SceneBundle } from '../model/bundle';
import type { RunRecord } from '../sim/runRecord';
import { angleBetween, type V3 } from './geometry';

export interface Splash {
  /** Seconds into the take when the first body centre went under. */
  time: number;
  /** Where on the surface (world, y the surface): the mean of the bodies' crossing points. */
  point: V3;
  /** The centre of mass's speed at that moment, m/s. */
  speed: number;
  /** The body axis's angle from vertical, degrees, 0 to 90 (head or feet first alike). */
  angle: number;
  /** The largest distance from `point` at which a body crossed the surface, m. */
  spread: number;
}

/** How long after the first crossing other bodies' crossings count toward the spread. */
const WINDOW_S = 0.2;

export function waterSplash(bundle: SceneBundle, record: RunRecord): Splash | null {
  const water = bundle.scene.water;
  if (!water) return null;
  const { character } = bundle;
  const y0 = water.surfaceY, n = record.bodyCount, stride = record.stride;
  let first = -1;
  for (let s = 1; s <= record.steps && first < 0; s++) {
    const p = record.pose(s);
    for (let i = 0; i < n; i++) if (p[i * stride + 1] < y0) { first = s; break; }
  }
  if (first < 0) return null;
  // Each body's crossing point, up to the end of the window.
  const crossed: (V3 | null)[] = new Array(n).fill(null);
  const last = Math.min(record.steps, first + Math.round(WINDOW_S / record.dt));
  for (let s = first; s <= last; s++) {
    const p = record.pose(s);
    for (let i = 0; i < n; i++) if (!crossed[i] && p[i * stride + 1] < y0) crossed[i] = [p[i * stride], y0, p[i * stride + 2]];
  }
  const points = crossed.filter((c): c is V3 => c !== null);
  const point: V3 = [points.reduce((a, c) => a + c[0], 0) / points.length, y0, points.reduce((a, c) => a + c[2], 0) / points.length];
  const spread = Math.max(...points.map((c) => Math.hypot(c[0] - point[0], c[2] - point[2])));
  const com = (step: number): V3 => {
    const p = record.pose(step);
    let m = 0;
    const c: V3 = [0, 0, 0];
    character.bodies.forEach((b, i) => {
      m += b.mass;
      for (let k = 0; k < 3; k++) c[k] += b.mass * p[i * stride + k];
    });
    return [c[0] / m, c[1] / m, c[2] / m];
  };
  const back = Math.min(first, Math.max(1, Math.round(0.01 / record.dt)));
  const a = com(first - back), b = com(first);
  const speed = Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) / (back * record.dt);
  const p = record.pose(first);
  const at = (name: string): V3 => {
    const i = character.bodyIndex(name);
    return [p[i * stride], p[i * stride + 1], p[i * stride + 2]];
  };
  const [f0, f1] = water.axisFrom.map(at);
  const to = at(water.axisTo);
  const axis: V3 = [to[0] - 0.5 * (f0[0] + f1[0]), to[1] - 0.5 * (f0[1] + f1[1]), to[2] - 0.5 * (f0[2] + f1[2])];
  const fromDown = angleBetween(axis, [0, -1, 0]) * (180 / Math.PI);
  return { time: first * record.dt, point, speed, angle: Math.min(fromDown, 180 - fromDown), spread };
}
