// The `airtime` command: headless simulation of motion files on the same .wasm the page runs.
//   airtime sim <motion.json | link> [--trajectory <out.json>] [--csv <out.csv>] [--bvh <out.bvh>]
//   airtime link <motion.json> [--base <url>]
//   airtime optimize <motion.json> --event <i> [--range s] [--samples n] [--out <file>]
//   airtime audit [motion.json ...]
//   airtime bench
//   airtime converge <motion.json> [--iterations 0,10,20,40,80]
import { PROFILE } from '../sim/abi';
import { benchOverlays } from './benchOverlays';
import { readFile, writeFile } from 'node:fs/promises';
import { performance } from 'node:perf_hooks';
import { parseArgs as parseNodeArgs } from 'node:util';
import { loadIndex, loadSceneBundle, type ModelIndex, type SceneBundle } from '../model/bundle';
import { ModelError } from '../model/check';
import { motionFromLink, motionToLink } from '../model/link';
import { parseMotion, serializeMotion, type Motion } from '../model/motion';
import { nodeReader, MODELS_DIR } from '../model/nodeReader';
import { loadModuleNode } from '../sim/loadModuleNode';
import { runMotion, type RunResult } from '../sim/runMotion';
import { bvh } from '../exports/bvh';
import { trajectoryCsv, trajectoryDocument } from '../exports/trajectory';
import { SimCore } from '../sim/SimCore';
import { judgeRun, sportOf, timingCostOf } from '../sports';
import { findStunt, scenePresets } from '../sports/find';
import { optimizeEvents } from '../sim/optimizeEvents';
import { goalFromLink, parseGoal } from '../model/goal';
import { evaluateTiming, firstAffectedStep, pickBest, planTiming, DEFAULT_RANGE, DEFAULT_SAMPLES } from '../sim/optimizeTiming';
import { MotionPlayer } from '../sim/MotionPlayer';
import { durationSteps } from '../sim/runMotion';
import { checkMotionActions } from '../model/motion';
import { jointGaps, takeoffOf } from '../analysis/convergence';

const USAGE = `usage:
  airtime sim <motion.json | link> [--trajectory <out.json>] [--csv <out.csv>] [--bvh <out.bvh>]
                                                               simulate a motion headlessly, print JSON;
                                                               write its trajectory (10 ms), as CSV, as BVH
  airtime link <motion.json> [--base <url>] [--goal <json>]    print a share link holding the motion (with a
                                                               goal, a challenge: '{"stunt":"205C","within":5}')
  airtime optimize <motion.json> --event <index from 0> [--range <s>] [--samples <n>] [--out <file>]
                                                               search the best time for one event
  airtime optimize <motion.json> --events <i,j,...> [--iterations <n>] [--range <s>] [--out <file>]
                                                               several events' times and x, y at once (Nelder-Mead)
  airtime audit [<motion.json> ...]                            physics audit (every preset by default): angular
                                                               momentum and fall in flight, self-overlap, arm line
  airtime find <scene> <code> [--from <motion.json>] [--budget <s>] [--seed <n>] [--out <file>]
                                                               search palette presses until the judge calls the
                                                               run <code> (105C, bLTL); print the verdict
  airtime check <link>                                         a challenge link: simulate its motion, judge it
                                                               and say whether it meets the link's goal
  airtime bench                                                real-time factor and optimization time
  airtime converge <motion.json> [--iterations <n,n,...>]      the motion at several solver iteration counts
                                                               (10,20,40,80; 0: ODE's direct solver, exact):
                                                               joint separation, take-off, verdict`;

const DEFAULT_BASE = 'http://127.0.0.1:4173/';

class UsageError extends Error {}

interface Options {
  positional: string[];
  flags: Map<string, string>;
}

/** node:util's parseArgs, strict: every option named in `valued` takes a value; anything else is a
 *  usage error that names the option. */
function parseArgs(args: string[], valued: string[]): Options {
  try {
    const { values, positionals } = parseNodeArgs({
      args,
      allowPositionals: true,
      strict: true,
      options: Object.fromEntries(valued.map((name) => [name, { type: 'string' as const }])),
    });
    return { positional: positionals, flags: new Map(Object.entries(values as Record<string, string>)) };
  } catch (e) {
    // Node's own messages name the option ("Unknown option '--x'", "Option '--out <value>' argument missing").
    throw new UsageError((e as Error).message.split('. ')[0]);
  }
}

async function readMotionArg(arg: string): Promise<{ motion: Motion; source: string }> {
  if (/^https?:\/\//.test(arg) || arg.includes('#motion=')) {
    const motion = motionFromLink(arg);
    if (!motion) throw new ModelError('share link', '', 'the link holds no motion (no #motion=... part)');
    return { motion, source: 'share link' };
  }
  let text: string;
  try {
    text = await readFile(arg, 'utf8');
  } catch {
    throw new ModelError(arg, '', 'cannot read the file');
  }
  return { motion: parseMotion(arg, text), source: arg };
}

async function simulate(bundle: SceneBundle, motion: Motion, source: string, trajectory: boolean) {
  const core = new SimCore(await loadModuleNode(), bundle);
  const t0 = performance.now();
  const result = runMotion(core, motion, { trajectory, source });
  const wallTime = (performance.now() - t0) / 1000;
  return { core, result, wallTime };
}

function summary(result: RunResult, wallTime: number) {
  const out: Record<string, unknown> = {
    simTime: Number(result.simTime.toFixed(6)),
    wallTime: Number(wallTime.toFixed(4)),
    realtimeFactor: Number((result.simTime / wallTime).toFixed(2)),
    steps: result.steps,
    stateHash: result.stateHash,
  };
  if (result.entry) {
    out.entryCost = Number(result.entry.cost.toFixed(6));
    out.entry = {
      firstTouch: result.entry.firstTouch ?? null,
      submerged: result.entry.submerged ?? null,
      angleAtTouchDeg: result.entry.angleAtTouchDeg === undefined ? null : Number(result.entry.angleAtTouchDeg.toFixed(3)),
      meanAngleDeg: result.entry.meanAngleDeg === undefined ? null : Number(result.entry.meanAngleDeg.toFixed(3)),
    };
  }
  if (result.blownUp) out.error = result.error;
  return out;
}

async function cmdSim(args: string[]): Promise<number> {
  const { positional, flags } = parseArgs(args, ['trajectory', 'csv', 'bvh']);
  if (positional.length !== 1) throw new UsageError('sim takes one motion file');
  const { motion, source } = await readMotionArg(positional[0]);
  const bundle = await loadSceneBundle(nodeReader, motion.scene);
  const trajectoryOut = flags.get('trajectory'), csvOut = flags.get('csv'), bvhOut = flags.get('bvh');
  const wantTrajectory = trajectoryOut !== undefined || csvOut !== undefined || bvhOut !== undefined;
  // A sport's judge reads the 10 ms trajectory, so runs of a judged sport always record it.
  const sport = sportOf(bundle);
  const { result, wallTime } = await simulate(bundle, motion, source, wantTrajectory || sport !== undefined);
  if (wantTrajectory) {
    const doc = trajectoryDocument(bundle, result);
    if (trajectoryOut) await writeFile(trajectoryOut, JSON.stringify(doc));
    if (csvOut) await writeFile(csvOut, trajectoryCsv(doc));
    if (bvhOut) await writeFile(bvhOut, bvh(bundle.character, doc));
  }
  const out = summary(result, wallTime);
  if (sport) {
    const verdict = judgeRun(bundle, result);
    out.judge = verdict ? sport.toJson(verdict) : null;
  }
  process.stdout.write(JSON.stringify(out) + '\n');
  return result.blownUp ? 3 : 0;
}

async function cmdLink(args: string[]): Promise<number> {
  const { positional, flags } = parseArgs(args, ['base', 'goal']);
  if (positional.length !== 1) throw new UsageError('link takes one motion file');
  const { motion } = await readMotionArg(positional[0]);
  await loadSceneBundle(nodeReader, motion.scene); // a link to a scene that does not exist helps nobody
  const goal = flags.has('goal') ? parseGoal(flags.get('goal')!) : undefined;
  process.stdout.write(motionToLink(motion, flags.get('base') ?? DEFAULT_BASE, goal) + '\n');
  return 0;
}

function numberFlag(flags: Map<string, string>, name: string, fallback: number): number {
  const raw = flags.get(name);
  if (raw === undefined) return fallback;
  const v = Number(raw);
  if (!Number.isFinite(v)) throw new UsageError(`--${name} needs a number, got "${raw}"`);
  return v;
}

/** Runs the timing optimization headlessly; returns the result and the wall time of the search. */
export async function optimizeMotion(core: SimCore, motion: Motion, eventIndex: number, range: number, samples: number) {
  let plan;
  try {
    plan = planTiming(motion.events, eventIndex, core.dt, range, samples);
  } catch (e) {
    throw new UsageError((e as Error).message);
  }
  const t0 = performance.now();
  // The state just before the earliest affected step: simulate the unchanged prefix once.
  const startStep = Math.max(0, firstAffectedStep(plan, motion.events, core.dt) - 1);
  const player = new MotionPlayer(core);
  player.start(motion.events);
  player.advance(startStep);
  const start = { step: startStep, bytes: core.saveSnapshot() };
  const costs = evaluateTiming(core, motion.events, eventIndex, plan.times.map((t, i) => (plan.valid[i] ? t : NaN)), start, durationSteps(core, motion), timingCostOf);
  const result = pickBest(plan, costs.map((c, i) => (plan.valid[i] ? c : null)), motion.events[eventIndex].t);
  return { result, wallTime: (performance.now() - t0) / 1000 };
}

async function cmdOptimize(args: string[]): Promise<number> {
  const { positional, flags } = parseArgs(args, ['event', 'events', 'iterations', 'range', 'samples', 'out']);
  if (positional.length !== 1) throw new UsageError('optimize takes one motion file');
  if (flags.has('events')) return cmdOptimizeEvents(positional[0], flags);
  if (!flags.has('event')) throw new UsageError('optimize needs --event <index from 0> (or --events <i,j,...>)');
  const { motion, source } = await readMotionArg(positional[0]);
  const bundle = await loadSceneBundle(nodeReader, motion.scene);
  checkMotionActions(source, motion, bundle.palette);
  const core = new SimCore(await loadModuleNode(), bundle);
  const eventIndex = numberFlag(flags, 'event', 0);
  const { result, wallTime } = await optimizeMotion(core, motion, eventIndex, numberFlag(flags, 'range', DEFAULT_RANGE), numberFlag(flags, 'samples', DEFAULT_SAMPLES));
  const out = flags.get('out');
  const improved = structuredClone(motion);
  if (result.best) improved.events[eventIndex].t = result.best.t;
  if (out) await writeFile(out, serializeMotion(improved));
  process.stdout.write(JSON.stringify({
    event: eventIndex,
    action: motion.events[eventIndex].action,
    samples: result.samples,
    previous: result.previous,
    best: result.best ?? null,
    wallTime: Number(wallTime.toFixed(4)),
    out: out ?? null,
  }) + '\n');
  return result.best ? 0 : 3;
}

/** --events: several events' times and (x, y) at once (Nelder-Mead, sim/optimizeEvents.ts). */
async function cmdOptimizeEvents(file: string, flags: Map<string, string>): Promise<number> {
  const { motion, source } = await readMotionArg(file);
  const bundle = await loadSceneBundle(nodeReader, motion.scene);
  checkMotionActions(source, motion, bundle.palette);
  const indices = flags.get('events')!.split(',').map((v) => Number(v.trim()));
  if (indices.some((i) => !Number.isInteger(i))) throw new UsageError(`--events takes event indices from 0, as 3,4,5: got "${flags.get('events')}"`);
  const core = new SimCore(await loadModuleNode(), bundle);
  const t0 = performance.now();
  let result;
  try {
    result = optimizeEvents(core, motion.events, indices, { step: 0 }, durationSteps(core, motion), timingCostOf,
      { iterations: numberFlag(flags, 'iterations', 60), range: numberFlag(flags, 'range', DEFAULT_RANGE) });
  } catch (e) {
    if (e instanceof RangeError) throw new UsageError(e.message);
    throw e;
  }
  const out = flags.get('out');
  if (out) await writeFile(out, serializeMotion({ ...motion, events: result.events }));
  process.stdout.write(JSON.stringify({
    events: indices, previous: result.previous, best: result.cost, evaluations: result.evaluations,
    changed: indices.map((i) => ({ index: i, action: motion.events[i].action, from: motion.events[i], to: result.events[i] })),
    wallTime: Number(((performance.now() - t0) / 1000).toFixed(3)), out: out ?? null,
  }) + '\n');
  return result.cost !== null && result.previous !== null && result.cost <= result.previous ? 0 : 3;
}

/** A challenge link's verdict, decided by simulating its motion (the link's word is never taken). */
async function cmdCheck(args: string[]): Promise<number> {
  const { positional } = parseArgs(args, []);
  if (positional.length !== 1) throw new UsageError('check takes one challenge link');
  const goal = goalFromLink(positional[0]);
  if (!goal) throw new UsageError('the link carries no goal (a challenge link has &goal=... after its motion)');
  const { motion, source } = await readMotionArg(positional[0]);
  const bundle = await loadSceneBundle(nodeReader, motion.scene);
  const sport = sportOf(bundle);
  if (!sport?.goal) throw new UsageError(`the ${bundle.scene.sport} sport has no goals`);
  const { result } = await simulate(bundle, motion, source, true);
  const verdict = judgeRun(bundle, result);
  const { met, why } = sport.goal.check(goal, verdict as never);
  process.stdout.write(JSON.stringify({ goal, says: sport.goal.describe(goal), met, why, judge: verdict ? sport.toJson(verdict) : null, stateHash: result.stateHash }) + '\n');
  return met ? 0 : 5;
}

/** Prints one JSON line: found or not, the verdict, the search's evaluations and seconds, the file written. */
async function cmdFind(args: string[]): Promise<number> {
  const { positional, flags } = parseArgs(args, ['from', 'budget', 'seed', 'out']);
  if (positional.length !== 2) throw new UsageError('find takes a scene and a code');
  const [sceneId, code] = positional;
  const index = await loadIndex(nodeReader);
  const bundle = await loadSceneBundle(nodeReader, sceneId, index);
  const sport = sportOf(bundle);
  const target = sport?.findTarget?.(code);
  if (!target) throw new UsageError(`${code} is not a stunt the ${bundle.scene.sport} judge can name`);
  const starts = flags.has('from')
    ? [(await readMotionArg(flags.get('from')!)).motion]
    : target.seed(await scenePresets(nodeReader, index, sceneId));
  if (!starts.length) throw new UsageError(`no preset of ${sceneId} to start from: give one with --from`);
  const budget = Number(flags.get('budget') ?? 120);
  if (!(budget > 0)) throw new UsageError('--budget is seconds, above 0');
  const core = new SimCore(await loadModuleNode(), bundle);
  const result = findStunt(core, bundle, target, starts, { budget, seed: Number(flags.get('seed') ?? 1) });
  const out = flags.get('out') ?? `${target.code.toLowerCase()}.found.json`;
  await writeFile(out, serializeMotion({ ...result.motion, name: `${target.code} (found)` }));
  process.stdout.write(JSON.stringify({
    code: target.code, found: result.found, evaluations: result.evaluations, seconds: Number(result.seconds.toFixed(1)),
    out, judge: result.verdict && sport ? sport.toJson(result.verdict) : null,
  }) + '\n');
  return result.found ? 0 : 4;
}

async function cmdAudit(args: string[]): Promise<number> {
  const { positional } = parseArgs(args, []);
  const index = await loadIndex(nodeReader);
  const items = positional.length
    ? await Promise.all(positional.map(async (f) => ({ name: f, ...(await readMotionArg(f)) })))
    : await Promise.all(index.motions.map(async (m) => ({ name: m.code ?? m.name, motion: parseMotion(m.file, await nodeReader(m.file)), source: m.file })));
  const cores = new Map<string, { core: SimCore; bundle: SceneBundle }>();
  let header = '';
  let skipped = 0;
  for (const item of items) {
    let c = cores.get(item.motion.scene);
    if (!c) {
      const bundle = await loadSceneBundle(nodeReader, item.motion.scene, index);
      c = { core: new SimCore(await loadModuleNode(), bundle), bundle };
      cores.set(item.motion.scene, c);
    }
    checkMotionActions(item.source, item.motion, c.bundle.palette);
    // Each sport audits its own presets; a new table starts where the sport changes.
    const audit = sportOf(c.bundle)?.audit;
    if (!audit) {
      skipped++;
      continue;
    }
    if (audit.header !== header) process.stdout.write((header ? '\n' : '') + (header = audit.header) + '\n');
    process.stdout.write(audit.line(c.core, c.bundle, item.motion, item.name) + '\n');
  }
  if (skipped) process.stderr.write(`audit: ${skipped} motion${skipped === 1 ? '' : 's'} of sports without an audit left out\n`);
  return 0;
}

/** The motion replayed with the scene's QuickStep iteration count replaced by each of several: what
 *  fewer (or more) sweeps cost in joint separation, in the take-off and in the verdict, and what
 *  they save in time. The row at the scene's own count is the motion as every other command runs it. */
async function cmdConverge(args: string[]): Promise<number> {
  const { positional, flags } = parseArgs(args, ['iterations']);
  if (positional.length !== 1) throw new UsageError('converge takes one motion file');
  const counts = (flags.get('iterations') ?? '10,20,40,80').split(',').map((s) => Number(s.trim()));
  // 0 is ODE's direct solver (dWorldStep, an exact solve of the step's LCP): the converged reference.
  const bad = counts.find((n) => !Number.isInteger(n) || n < 0 || n > 500);
  if (bad !== undefined) throw new UsageError(`--iterations takes whole numbers from 0 (ODE's direct solver) to 500, got "${flags.get('iterations')}"`);
  const { motion, source } = await readMotionArg(positional[0]);
  const bundle = await loadSceneBundle(nodeReader, motion.scene);
  checkMotionActions(source, motion, bundle.palette);
  const module = await loadModuleNode();
  const surfaceY = bundle.scene.water ? bundle.scene.water.surfaceY : null;
  const mm = (m: number) => (m * 1000).toFixed(2);
  const authored = bundle.scene.physics.solverIterations;
  process.stdout.write(`${source} (scene ${bundle.scene.id}, ${authored === 0 ? "ODE's direct solver" : `${authored} iterations`} as authored; 0 below is the direct solver)\n`);
  process.stdout.write('| iterations | µs per step | judged | joint gap touching (mm) | joint gap free (mm) | worst joint | take-off upward speed | L at take-off | state hash |\n');
  process.stdout.write('|---|---|---|---|---|---|---|---|---|\n');
  for (const n of counts) {
    const variant: SceneBundle = { ...bundle, scene: { ...bundle.scene, physics: { ...bundle.scene.physics, solverIterations: n } } };
    const core = new SimCore(module, variant);
    const result = runMotion(core, motion, { trajectory: true, source });
    // Timed on a second run without the trajectory, whose recording would count in the µs.
    const t0 = performance.now();
    runMotion(core, motion, { source });
    const us = ((performance.now() - t0) * 1000) / result.steps;
    const frames = result.trajectory ?? [];
    const gaps = jointGaps(bundle.character, frames);
    const takeoff = takeoffOf(bundle.character, frames, surfaceY);
    const verdict = judgeRun(variant, result);
    const cells = [
      String(n), us.toFixed(1), result.blownUp ? 'blew up' : verdict?.code || '-', mm(gaps.touching), mm(gaps.free), gaps.worstJoint,
      takeoff ? `${takeoff.verticalSpeed.toFixed(2)} m/s` : '-', takeoff ? `${takeoff.momentum.toFixed(1)} kg m²/s` : '-', result.stateHash,
    ];
    process.stdout.write(`| ${cells.join(' | ')} |\n`);
  }
  return 0;
}

/** Each scene's benchmark motion and target (index.json's scenes[].bench). */
function benchOf(scene: ModelIndex['scenes'][number]) {
  if (!scene.bench) throw new Error(`bench: index.json gives scene "${scene.id}" no "bench" {motion, realtimeTarget}`);
  return scene.bench;
}

/** µs per step, per phase the run has steps in and per part of the step (sim_set_profile's). */
function stepProfile(phases: number[][]) {
  const out: Record<string, Record<string, number>> = {};
  const round = (x: number) => Number(x.toFixed(1));
  PROFILE.phases.forEach((name, i) => {
    const p = phases[i], steps = p[PROFILE.steps];
    if (steps === 0) return;
    const per = (k: number) => p[k] / steps;
    const parts = { servos: per(PROFILE.servos), media: per(PROFILE.media), controllers: per(PROFILE.controllers), collision: per(PROFILE.collision),
      rows: per(PROFILE.rows), iterations: per(PROFILE.iterations), after: per(PROFILE.after) };
    out[name] = { steps, microsecondsPerStep: round(Object.values(parts).reduce((a, b) => a + b, 0)), ...Object.fromEntries(Object.entries(parts).map(([k, v]) => [k, round(v)])) };
  });
  return out;
}

async function benchScenes() {
  const index = await loadIndex(nodeReader);
  const rows = [];
  for (const scene of index.scenes) {
    const entry = benchOf(scene);
    const motion = parseMotion(entry.motion, await nodeReader(entry.motion));
    const core = new SimCore(await loadModuleNode(), await loadSceneBundle(nodeReader, scene.id, index));
    // Warm-up; what it allocates is ODE's buffers growing to the run's needs, once.
    const before = core.allocationCount();
    runMotion(core, motion);
    const warmUpAllocations = core.allocationCount() - before;
    const runs: number[] = [];
    let simTime = 0;
    const timedFrom = core.allocationCount();
    for (let i = 0; i < 5; i++) {
      const t0 = performance.now();
      simTime = runMotion(core, motion).simTime;
      runs.push((performance.now() - t0) / 1000);
    }
    runs.sort((x, y) => x - y);
    const timedAllocations = core.allocationCount() - timedFrom;
    // The profile: one more run, its steps timed part by part (the clock's own cost included).
    core.setProfile(true, true);
    runMotion(core, motion);
    const profile = stepProfile(core.profile());
    core.setProfile(false);
    rows.push({
      scene: scene.id,
      motion: entry.motion,
      simTime: Number(simTime.toFixed(3)),
      bodies: core.bodyCount,
      realtimeFactor: Number((simTime / runs[2]).toFixed(1)),
      microsecondsPerStep: Number(((runs[2] / (simTime / core.dt)) * 1e6).toFixed(2)),
      target: entry.realtimeTarget,
      // Heap allocations in the core: in the warm-up run, and in the five timed runs after it.
      allocations: { warmUp: warmUpAllocations, timedRuns: timedAllocations },
      profile,
    });
  }
  return rows;
}

async function cmdBench(): Promise<number> {
  // The headline figures: the first scene's benchmark motion, and the optimizer on its last event.
  const first = benchOf((await loadIndex(nodeReader)).scenes[0]);
  const file = MODELS_DIR + first.motion;
  const motion = parseMotion(file, await readFile(file, 'utf8'));
  const bundle = await loadSceneBundle(nodeReader, motion.scene);
  const core = new SimCore(await loadModuleNode(), bundle);
  runMotion(core, motion); // warm-up: lets the engine tier up the wasm
  const runs: number[] = [];
  let simTime = 0;
  for (let i = 0; i < 5; i++) {
    const t0 = performance.now();
    const r = runMotion(core, motion);
    runs.push((performance.now() - t0) / 1000);
    simTime = r.simTime;
  }
  runs.sort((a, b) => a - b);
  const median = runs[2];
  const last = motion.events.length - 1;
  const optimizations: number[] = [];
  for (let i = 0; i < 3; i++) optimizations.push((await optimizeMotion(core, motion, last, DEFAULT_RANGE, DEFAULT_SAMPLES)).wallTime);
  optimizations.sort((a, b) => a - b);
  const out = {
    benchmark: `${first.motion}, headless, one core`,
    simTime: Number(simTime.toFixed(3)),
    steps: Math.round(simTime / core.dt),
    wallTimeMedian: Number(median.toFixed(4)),
    realtimeFactor: Number((simTime / median).toFixed(1)),
    microsecondsPerStep: Number(((median / (simTime / core.dt)) * 1e6).toFixed(2)),
    optimizationSamples: DEFAULT_SAMPLES,
    optimizationEvent: `${last} (${motion.events[last].action})`,
    optimizationWallTime: Number(optimizations[1].toFixed(4)),
    targets: `realtimeFactor >= ${first.realtimeTarget}; optimizationWallTime < 1 s; overlays.frameUpdateMicroseconds.p95 < 2000`,
    overlays: benchOverlays(core, motion),
    scenes: await benchScenes(),
  };
  process.stdout.write(JSON.stringify(out, null, 2) + '\n');
  return 0;
}

export async function main(argv: string[]): Promise<number> {
  const [command, ...rest] = argv;
  try {
    if (command === 'sim') return await cmdSim(rest);
    if (command === 'link') return await cmdLink(rest);
    if (command === 'optimize') return await cmdOptimize(rest);
    if (command === 'audit') return await cmdAudit(rest);
    if (command === 'bench') return await cmdBench();
    if (command === 'find') return await cmdFind(rest);
    if (command === 'check') return await cmdCheck(rest);
    if (command === 'converge') return await cmdConverge(rest);
    if (command === undefined || command === 'help' || command === '--help') {
      process.stdout.write(USAGE + '\n');
      return command === undefined ? 2 : 0;
    }
    throw new UsageError(`unknown command "${command}"`);
  } catch (e) {
    if (e instanceof UsageError) {
      process.stderr.write(`airtime: ${e.message}\n${USAGE}\n`);
      return 2;
    }
    // Every expected failure (bad file, bad model, simulation error) is one line, no stack.
    process.stderr.write(`airtime: ${(e as Error).message}\n`);
    return 1;
  }
}
