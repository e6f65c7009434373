// Preset authoring aid: searches the times and (x, y) of a dive's palette events until the dive
// judge calls it the target code with a clean head-first entry, the legs extended at take-off and
// the arms locked overhead at the entry. It only moves palette events, so what it writes is a
// motion a user could have pressed. How the platform presets were made.
//   npx tsx web/src/sports/diving/author.ts <spec.json> [seed]
//   npx tsx web/src/sports/diving/author.ts --from <motion.json> --code <code> [--iterations n] [--spread s]
//                                     [--focus rotation] [--out file] [seed]
// spec: { code, name, out, iterations?, events: [{t, action, x, y, vary?: {t?: [lo,hi], x?: [lo,hi], y?: [lo,hi]}}] }
// With --from, the motion's events are the start and every event but those at t = 0 may move by up
// to --spread seconds (default 0.3). --focus rotation is a first stage for a hard dive: it chases the
// somersault count alone, leaving the arms for a second, normal run from its result.
import { readFileSync, writeFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { armLineAtHeadEntry, auditFlight, deepestSelfOverlap } from '../../analysis/flightAudit';
import { angleBetween, rotate, type V3 } from '../../analysis/geometry';
import { judgeRun } from './judgeRun';
import { loadSceneBundle } from '../../model/bundle';
import { parseMotion, serializeMotion, type MotionEvent } from '../../model/motion';
import { nodeReader } from '../../model/nodeReader';
import { loadModuleNode } from '../../sim/loadModuleNode';
import { runMotion } from '../../sim/runMotion';
import { SimCore } from '../../sim/SimCore';
import { perturbPresses } from '../pressSearch';
import { parseDiveCode } from './difficulty';
import { diveCodeDistance } from './find';

interface SpecEvent extends MotionEvent {
  vary?: { t?: [number, number]; x?: [number, number]; y?: [number, number] };
}
interface Spec {
  code: string;
  name: string;
  out: string;
  iterations?: number;
  events: SpecEvent[];
}

/** The acceptance rules: each a bound the search must meet with some margin. */
export const AUTHORING_RULES = {
  /** Body axis from vertical at the first touch of the water, degrees. */
  entryAngle: 12,
  /** Knee bend at the take-off of a straight dive, degrees: the legs leave extended. */
  takeoffKneeStraight: 25,
  /** Knee bend at any dive's take-off, degrees: no dive falls off from a crouch (pikes and tucks may
   *  start folding as the feet leave). */
  takeoffKnee: 60,
  /** Each arm's line against the trunk as the head enters, degrees: arms locked overhead (hands
   *  together overhead put each arm about 19 degrees in from the trunk's axis). */
  armLine: 30,
  /** The hands' gap as the head enters, metres between the forearm ends (touching is 8 cm). */
  handGap: 0.14,
  /** Deepest overlap of two segments no joint connects, metres (the tests allow 5 mm). */
  selfOverlap: 0.004,
  /** Angular momentum drift over the free flight (the tests allow 1 %). */
  momentumDrift: 0.008,
} as const;

const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: { from: { type: 'string' }, code: { type: 'string' }, iterations: { type: 'string' }, out: { type: 'string' }, spread: { type: 'string' }, focus: { type: 'string' } },
});
const spread = Number(values.spread ?? 0.3);
function specFrom(): Spec {
  if (!values.from) return JSON.parse(readFileSync(positionals[0], 'utf8')) as Spec;
  const motion = parseMotion(values.from, readFileSync(values.from, 'utf8'));
  const events: SpecEvent[] = motion.events.map((e) => ({
    ...e,
    vary: e.t === 0 ? { x: [0, 1], y: [0, 1] } : { t: [Math.max(0.02, e.t - spread), e.t + spread], x: [0, 1], y: [0, 1] },
  }));
  return { code: values.code ?? motion.name, name: motion.name, out: values.out ?? values.from, iterations: Number(values.iterations ?? 400), events };
}
const spec = specFrom();
let seed = Number(positionals[values.from ? 0 : 1] ?? 1);
const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);

const bundle = await loadSceneBundle(nodeReader, 'platform-5m');
const core = new SimCore(await loadModuleNode(), bundle);
const C = bundle.character;
const parsed = parseDiveCode(spec.code);
if (!parsed) throw new Error(`"${spec.code}" is not a dive code`);
const target = parsed;
const DEG = 180 / Math.PI;
const b = (n: string) => C.bodyIndex(n);

/** Trunk-to-thigh and knee bends (degrees, the larger side) in a trajectory pose. */
function bends(pose: number[][]): { trunk: number; knee: number } {
  let trunk = 0, knee = 0;
  const flat = pose.flat();
  const down = (i: number): V3 => rotate(flat, i * 13 + 3, [0, -1, 0]);
  for (const side of ['l', 'r']) {
    const thigh = down(b(`thigh_${side}`)), shank = down(b(`shank_${side}`));
    trunk = Math.max(trunk, angleBetween(down(b('torso')), thigh) * DEG);
    knee = Math.max(knee, angleBetween(thigh, shank) * DEG);
  }
  return { trunk, knee };
}

/** Lower is better; below 1 only when every rule holds. */
function score(events: MotionEvent[]) {
  const result = runMotion(core, { scene: 'platform-5m', name: spec.name, events }, { trajectory: true });
  const verdict = judgeRun(bundle, result);
  if (!verdict || !verdict.entry || result.entry?.submerged === undefined) return { value: 100, verdict, result, notes: '' };
  const frames = result.trajectory!;
  let free = 0, left = false, retouch = false;
  for (const f of frames) {
    if (result.entry.firstTouch !== undefined && f.t >= result.entry.firstTouch) break;
    free = f.touching.length ? 0 : free + 1;
    if (free >= 10) left = true;
    if (left && f.touching.length) retouch = true;
  }
  let value = 0;
  // --focus rotation: a first stage that only chases the somersaults (the arms come after).
  // The code (find.ts's distance, which the page's "find me a …" uses too).
  const off = diveCodeDistance(verdict, target);
  value += off.rotation * (values.focus === 'rotation' ? 10 : 1) + off.code;
  if (retouch) value += 3;
  if (!verdict.entry.headFirst) value += 2;
  // The position must be clear of the judge's thresholds, so both judging paths agree with room.
  const h = verdict.held;
  const margin = target.position === 'B' ? Math.max(0, 0.25 - h.pike) + Math.max(0, h.tuck - 0.08)
    : target.position === 'C' ? Math.max(0, 0.25 - h.tuck)
    : target.position === 'A' ? Math.max(0, h.tuck - 0.08) + Math.max(0, h.pike - 0.08) + Math.max(0, 0.85 - h.straightShare) * 2 : 0;
  value += margin * 4;
  const R = AUTHORING_RULES;
  if (verdict.entry.angleDeg > R.entryAngle) value += (verdict.entry.angleDeg - R.entryAngle) / 10;
  // The take-off: the last frame on the platform.
  const takeoff = frames.findIndex((f) => f.t >= verdict.takeoffTime - 1e-9);
  const bend = bends(frames[Math.max(0, takeoff)].bodies);
  const takeoffExcess = Math.max(0, bend.knee - (target.position === 'A' ? R.takeoffKneeStraight : R.takeoffKnee));
  value += takeoffExcess / 20;
  const arms = armLineAtHeadEntry(C, frames, bundle.scene.water!.surfaceY, { torso: 'torso', head: 'head', upperArms: ['upper_arm_l', 'upper_arm_r'], forearms: ['forearm_l', 'forearm_r'] });
  const armExcess = arms ? Math.max(0, Math.max(arms.leftDeg, arms.rightDeg) - R.armLine) + Math.max(0, arms.handGap - R.handGap) * 100 : 90;
  if (values.focus !== 'rotation') value += armExcess / 20;
  const overlapExcess = Math.max(0, deepestSelfOverlap(C, frames).depth - R.selfOverlap);
  value += overlapExcess * 100;
  const flight = auditFlight(C, frames, bundle.scene.water!.surfaceY);
  const driftExcess = flight ? Math.max(0, flight.momentumDrift - R.momentumDrift) : 1;
  value += driftExcess * 100;
  const ok = verdict.code === spec.code && !retouch && verdict.entry.headFirst && verdict.entry.angleDeg <= R.entryAngle && margin === 0 &&
    takeoffExcess === 0 && armExcess === 0 && overlapExcess === 0 && driftExcess === 0;
  // Below 1 only when every rule holds; above it the violations still grade the trials.
  value = ok ? Math.min(0.99, result.entry.cost + verdict.entry.angleDeg / 1000) : 1 + value;
  const notes = `takeoff trunk ${bend.trunk.toFixed(0)} knee ${bend.knee.toFixed(0)}, arms ${arms ? Math.max(arms.leftDeg, arms.rightDeg).toFixed(0) : '-'}° hands ${arms ? (arms.handGap * 100).toFixed(0) : '-'} cm, overlap ${(deepestSelfOverlap(C, frames).depth * 1000).toFixed(1)} mm, drift ${flight ? (flight.momentumDrift * 100).toFixed(2) : '-'} %`;
  return { value, verdict, result, notes };
}

let best = spec.events.map(({ t, action, x, y }) => ({ t, action, x, y }));
/** A press lands on a simulation step: times are written as the step's time, as the page records them. */
function onStep(t: number): number {
  return Number((Math.round(t / core.dt) * core.dt).toFixed(6));
}
let bestScore = score(best);
console.log('start', bestScore.value.toFixed(4), bestScore.verdict?.summary, bestScore.notes);
const iterations = spec.iterations ?? 400;
let scale = 1;
for (let i = 0; i < iterations; i++) {
  if (i % 100 === 99) scale *= 0.6;
  const trial = perturbPresses(best, scale, { range: (k, key) => spec.events[k].vary?.[key] ?? null, keep: 0.4, random, onStep });
  const s = score(trial);
  if (s.value < bestScore.value) {
    best = trial;
    bestScore = s;
    console.log(i, s.value.toFixed(4), s.verdict?.summary, `mean ${s.result.entry?.meanAngleDeg?.toFixed(1)}`, s.notes);
  }
}
writeFileSync(spec.out, serializeMotion({ scene: 'platform-5m', name: spec.name, events: best }));
console.log('best', bestScore.value.toFixed(4), bestScore.verdict?.summary, bestScore.notes, JSON.stringify(best));
