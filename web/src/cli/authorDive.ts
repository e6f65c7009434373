// Preset authoring aid: searches the times and (x, y) of a dive's palette events until the dive
// judge calls it the target code with a clean head-first entry. It only moves palette events, so
// what it writes is a motion a user could have pressed. How the 28 platform presets were made.
//   npx tsx web/src/cli/authorDive.ts <spec.json> [seed]
// spec: { code, name, out, iterations?, events: [{t, action, x, y, vary?: {t?: [lo,hi], x?: [lo,hi], y?: [lo,hi]}}] }
import { readFileSync, writeFileSync } from 'node:fs';
import { judgeRun } from '../judge/judgeRun';
import { loadSceneBundle } from '../model/bundle';
import { serializeMotion, type MotionEvent } from '../model/motion';
import { nodeReader } from '../model/nodeReader';
import { loadModuleNode } from '../sim/loadModuleNode';
import { runMotion } from '../sim/runMotion';
import { SimCore } from '../sim/SimCore';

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

const spec = JSON.parse(readFileSync(process.argv[2], 'utf8')) as Spec;
let seed = Number(process.argv[3] ?? 1);
const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);

const bundle = await loadSceneBundle(nodeReader, 'platform-5m');
const core = new SimCore(await loadModuleNode(), bundle);
const target = {
  group: Number(spec.code.length === 5 ? spec.code[1] : spec.code[0]),
  half: Number(spec.code[2]),
  twists: spec.code.length === 5 ? Number(spec.code[3]) : 0,
  position: spec.code.at(-1)!,
};
const GROUPS = ['forward', 'back', 'reverse', 'inward'];

/** Lower is better; below 1 only when the judge gives the target code, head first, no retouch. */
function score(events: MotionEvent[]) {
  const result = runMotion(core, { scene: 'platform-5m', name: spec.name, events }, { trajectory: true });
  const verdict = judgeRun(bundle, result);
  if (!verdict || !verdict.entry || result.entry?.submerged === undefined) return { value: 100, verdict, result };
  const frames = result.trajectory!;
  let free = 0, left = false, retouch = false;
  for (const f of frames) {
    if (result.entry.firstTouch !== undefined && f.t >= result.entry.firstTouch) break;
    free = f.touching.length ? 0 : free + 1;
    if (free >= 10) left = true;
    if (left && f.touching.length) retouch = true;
  }
  let value = 0;
  const wantRotation = target.half * 180;
  value += Math.abs(Math.abs(verdict.rotationDeg) - wantRotation) / 90;
  if (verdict.baseGroup !== GROUPS[target.group - 1]) value += 4;
  if (verdict.position !== target.position) value += 2;
  if (Math.abs(verdict.twistDeg) / 180 - target.twists !== 0) value += Math.abs(Math.abs(verdict.twistDeg) / 180 - target.twists);
  if (retouch) value += 3;
  if (!verdict.entry.headFirst) value += 2;
  // The position must be clear of the judge's 0.15 s hold rule, so both judging paths agree.
  const h = verdict.held;
  const margin = target.position === 'B' ? Math.max(0, 0.25 - h.pike) + Math.max(0, h.tuck - 0.08)
    : target.position === 'C' ? Math.max(0, 0.25 - h.tuck)
    : target.position === 'A' ? Math.max(0, h.tuck - 0.08) + Math.max(0, h.pike - 0.08) : 0;
  value += margin * 4;
  // The presets must enter within 15 degrees of vertical: aim for 12 to leave a margin.
  if (verdict.entry.angleDeg > 12) value += (verdict.entry.angleDeg - 12) / 10;
  if (verdict.code !== spec.code || retouch || !verdict.entry.headFirst || verdict.entry.angleDeg > 12 || margin > 0) value = Math.max(value, 1);
  else value = Math.min(0.99, result.entry.cost + verdict.entry.angleDeg / 1000);
  return { value, verdict, result };
}

let best = spec.events.map(({ t, action, x, y }) => ({ t, action, x, y }));
let bestScore = score(best);
console.log('start', bestScore.value.toFixed(4), bestScore.verdict?.summary);
const iterations = spec.iterations ?? 400;
let scale = 1;
for (let i = 0; i < iterations; i++) {
  if (i % 100 === 99) scale *= 0.6;
  const trial = best.map((e, k) => {
    const vary = spec.events[k].vary ?? {};
    const out = { ...e };
    for (const key of ['t', 'x', 'y'] as const) {
      const r = vary[key];
      if (!r || random() < 0.4) continue;
      // Mostly local steps that shrink over the run; now and then a jump anywhere in the range.
      const v = random() < 0.08 ? r[0] + random() * (r[1] - r[0]) : out[key] + (random() - 0.5) * (r[1] - r[0]) * 0.5 * scale;
      out[key] = Math.round(Math.min(r[1], Math.max(r[0], v)) * 1000) / 1000;
    }
    return out;
  });
  for (let k = 1; k < trial.length; k++) if (trial[k].t <= trial[k - 1].t) trial[k].t = Math.round((trial[k - 1].t + 0.02) * 1000) / 1000;
  const s = score(trial);
  if (s.value < bestScore.value) {
    best = trial;
    bestScore = s;
    console.log(i, s.value.toFixed(4), s.verdict?.summary, `mean ${s.result.entry?.meanAngleDeg?.toFixed(1)}`);
  }
}
writeFileSync(spec.out, serializeMotion({ scene: 'platform-5m', name: spec.name, events: best }));
console.log('best', bestScore.value.toFixed(4), bestScore.verdict?.summary, JSON.stringify(best));
