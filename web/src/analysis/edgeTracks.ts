// The tracks an edged body (a board, a ski: a body whose material has an edge model on some surface)
// leaves in the snow, from a recorded run: every 10 ms that it touched the surroundings, the point
// under its lower edge. Worked out once per take, for the view to draw; sport-neutral.
import type { SceneBundle } from '../model/bundle';
import type { RunRecord } from '../sim/runRecord';
import { cross, rotate, type V3 } from './geometry';

const EVERY_S = 0.01;

/** One stretch on the snow: its points (flat x y z), the first at `start` seconds, one every `every`. */
export interface EdgeTrack {
  points: Float32Array;
  start: number;
  every: number;
}

/**
 * Polylines, one per stretch on the snow (a stretch ends when the body leaves it), in time order
 * per body. The lower edge: the body's centre less half its thickness along its up axis, moved
 * half its width toward the side of its base that hangs lower in the world.
 */
export function edgeTracks(bundle: SceneBundle, record: RunRecord): EdgeTrack[] {
  const { character, scene } = bundle;
  const out: EdgeTrack[] = [];
  for (const m of scene.contactMaterials) {
    if (!m.edge) continue;
    const up: V3 = m.edge.up;
    const side = cross(m.axis, up);
    character.bodies.forEach((b, i) => {
      if (b.material !== m.material || b.shape.type !== 'box') return;
      const size = b.shape.size;
      const half = (v: number[]) => 0.5 * Math.abs(v[0] * size[0] + v[1] * size[1] + v[2] * size[2]);
      const thick = half(up), width = half(side);
      const every = Math.max(1, Math.round(EVERY_S / record.dt));
      let line: number[] = [];
      let start = 0;
      const flush = () => {
        if (line.length >= 6) out.push({ points: Float32Array.from(line), start, every: every * record.dt });
        line = [];
      };
      for (let k = every; k <= record.steps; k += every) {
        let touched = 0;
        for (let s = k - every + 1; s <= k; s++) touched |= record.touching(s);
        if (!((touched >>> i) & 1)) {
          flush();
          continue;
        }
        if (line.length === 0) start = k * record.dt;
        const p = record.pose(k);
        const o = i * record.stride;
        const u = rotate(p, o + 3, up), sd = rotate(p, o + 3, side);
        const toward = sd[1] <= 0 ? 1 : -1; // the side that hangs lower
        line.push(
          p[o] - u[0] * thick + sd[0] * width * toward,
          p[o + 1] - u[1] * thick + sd[1] * width * toward,
          p[o + 2] - u[2] * thick + sd[2] * width * toward,
        );
      }
      flush();
    });
  }
  return out;
}

