// Runs a whole motion from time 0 on a SimCore: the one definition of "simulating a motion file"
// that the CLI, the tests and the page's final-state hash share.
import type { Motion } from '../model/motion';
import { checkMotionActions, controlTrackOf } from '../model/motion';
import { STATE_DOUBLES_PER_BODY } from './abi';
import { MotionPlayer } from './MotionPlayer';
import type { EntryMetrics, SimCore } from './SimCore';

export const TRAJECTORY_DT = 0.01;

export interface TrajectoryFrame {
  t: number;
  touching: number[];
  bodies: number[][];
}

export interface RunResult {
  simTime: number;
  steps: number;
  stateHash: string;
  blownUp: boolean;
  error?: string;
  entry?: EntryMetrics;
  trajectory?: TrajectoryFrame[];
  /** Seconds between trajectory frames. */
  trajectoryDt: number;
  /** With the trajectory: per step k, the bodies that touched the surroundings in the step ending
   *  at k, body i as bit i. */
  touching?: Int32Array;
}

export function durationSteps(core: SimCore, motion: Motion): number {
  return Math.round((motion.duration ?? core.bundle.scene.duration) / core.dt);
}

export interface RunOptions {
  /** Record the trajectory (every TRAJECTORY_DT) and every step's contacts. */
  trajectory?: boolean;
  /** Called after every step (the run then goes one step at a time), as the probe run reads the core. */
  onStep?: (core: SimCore) => void;
  /** Names the motion in messages. */
  source?: string;
}

export function runMotion(core: SimCore, motion: Motion, options: RunOptions = {}): RunResult {
  checkMotionActions(options.source ?? 'motion', motion, core.bundle.palette);
  const player = new MotionPlayer(core);
  player.setControls(controlTrackOf(options.source ?? 'motion', motion, core.bundle.palette));
  player.start(motion.events);
  const total = durationSteps(core, motion);
  const sampleEvery = Math.max(1, Math.round(TRAJECTORY_DT / core.dt));
  const trajectory: TrajectoryFrame[] | undefined = options.trajectory ? [] : undefined;
  const state = new Float64Array(core.bodyCount * STATE_DOUBLES_PER_BODY);
  const touch = new Int32Array(core.bodyCount);
  const sample = () => {
    core.readState(state, touch);
    const bodies: number[][] = [];
    for (let b = 0; b < core.bodyCount; b++) bodies.push(Array.from(state.subarray(b * 13, b * 13 + 13)));
    const touching: number[] = [];
    touch.forEach((v, i) => v && touching.push(i));
    trajectory!.push({ t: Number((core.stepCount * core.dt).toFixed(6)), touching, bodies });
  };
  // With a trajectory or a step hook, the run goes one step at a time (every step's contact).
  const touchMasks = trajectory ? new Int32Array(total + 1) : undefined;
  const onStep = options.onStep;
  const stepwise = trajectory !== undefined || onStep !== undefined;
  if (trajectory) sample();
  while (!player.finished(total)) {
    player.advanceRun(stepwise ? 1 : 1000, total);
    onStep?.(core);
    if (!trajectory) continue;
    touchMasks![core.stepCount] = core.touchingMask;
    if (core.stepCount % sampleEvery === 0) sample();
  }
  const result: RunResult = {
    simTime: core.time,
    steps: core.stepCount,
    stateHash: core.stateHash(),
    blownUp: core.blownUp,
    trajectory,
    trajectoryDt: sampleEvery * core.dt,
    touching: touchMasks,
  };
  if (core.blownUp) result.error = core.blowUpMessage()!;
  if (core.bundle.scene.water) result.entry = core.entryMetrics();
  return result;
}
