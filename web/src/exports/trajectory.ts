// A take's trajectory as a file: the one document the CLI's `sim --trajectory` writes and the page
// downloads (every 10 ms: each body's position, orientation, linear and angular velocity, and the
// bodies touching the surroundings), and the same numbers as CSV, one row per sample.
import type { SceneBundle } from '../model/bundle';
import type { RunResult, TrajectoryFrame } from '../sim/runMotion';

export interface TrajectoryDoc {
  format: 'airtime-trajectory';
  version: 1;
  /** Seconds between frames. */
  dt: number;
  gravity: [number, number, number];
  waterSurfaceY: number | null;
  bodies: { name: string; mass: number; inertia: number[] }[];
  /** Per frame: t, the touching bodies' indices, per body px py pz qx qy qz qw vx vy vz wx wy wz. */
  frames: TrajectoryFrame[];
}

export function trajectoryDocument(bundle: SceneBundle, result: RunResult): TrajectoryDoc {
  const { character, scene } = bundle;
  if (!result.trajectory) throw new Error('the run was simulated without its trajectory');
  return {
    format: 'airtime-trajectory',
    version: 1,
    dt: result.trajectoryDt,
    gravity: [0, scene.physics.gravity, 0],
    waterSurfaceY: scene.water ? scene.water.surfaceY : null,
    bodies: character.bodies.map((b) => ({ name: b.name, mass: b.mass, inertia: [...b.inertia, 0, 0, 0] })),
    frames: result.trajectory,
  };
}

const COLUMNS = ['px', 'py', 'pz', 'qx', 'qy', 'qz', 'qw', 'vx', 'vy', 'vz', 'wx', 'wy', 'wz'];

/** One header row (t, then body.column for each body, then touching), one row per frame; SI units. */
export function trajectoryCsv(doc: TrajectoryDoc): string {
  const header = ['t', ...doc.bodies.flatMap((b) => COLUMNS.map((c) => `${b.name}.${c}`)), 'touching'];
  const rows = doc.frames.map((f) => [String(f.t), ...f.bodies.flatMap((s) => s.map((v) => String(v))), f.touching.map((i) => doc.bodies[i].name).join(' ')]);
  return [header, ...rows].map((r) => r.map(csvField).join(',')).join('\n') + '\n';
}

function csvField(s: string): string {
  return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}
