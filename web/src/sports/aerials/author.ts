// Preset authoring aid for aerial jumps: searches the times and (x, y) of a jump's palette events
// until the aerials judge calls it the target code, landed on the skis, and the skier rides away
// standing. It only moves palette events, so what it writes is a motion a user could have pressed.
//   npx tsx web/src/sports/aerials/author.ts --from <motion.json> --code <bLTL> [--iterations n] [--spread s] [--out file] [seed]
import { readFileSync, writeFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { dot, rotate } from '../../analysis/geometry';
import { parseJumpCode } from './aerialsJudge';
import { judgeAerialsRun } from './aerialsRun';
import { loadSceneBundle } from '../../model/bundle';
import { parseMotion, serializeMotion, type Motion, type MotionEvent } from '../../model/motion';
import { nodeReader } from '../../model/nodeReader';
import { loadModuleNode } from '../../sim/loadModuleNode';
import { runMotion } from '../../sim/runMotion';
import { SimCore } from '../../sim/SimCore';
import { perturbPresses } from '../pressSearch';

const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: { from: { type: 'string' }, code: { type: 'string' }, iterations: { type: 'string' }, out: { type: 'string' }, spread: { type: 'string' } },
});
if (!values.from || !values.code) throw new Error('usage: sports/aerials/author.ts --from <motion.json> --code <code> [--iterations n] [--spread s] [--out file] [seed]');
const motion = parseMotion(values.from, readFileSync(values.from, 'utf8'));
const code = values.code;
const spread = Number(values.spread ?? 0.3);
const iterations = Number(values.iterations ?? 300);
let seed = Number(positionals[0] ?? 1);
const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);

const bundle = await loadSceneBundle(nodeReader, motion.scene);
const core = new SimCore(await loadModuleNode(), bundle);
const C = bundle.character;
const jump = parseJumpCode(code);
if (!jump) throw new Error(`"${code}" is not a jump code (b or f, then 1 to 3 of L, T, P, H, F, dF)`);
const flips = jump.letters;
const direction = jump.direction === 'b' ? -1 : 1;
const LANDING_COST = { landed: 0, 'hand drag': 2, 'back slap': 3, fall: 5 } as const;
const onStep = (t: number) => Number((Math.round(t / core.dt) * core.dt).toFixed(6));

function score(events: MotionEvent[]) {
  const result = runMotion(core, { ...motion, events } as Motion, { trajectory: true });
  const v = judgeAerialsRun(bundle, result);
  if (!v || result.blownUp) return { value: 100, v, notes: 'no flight' };
  let value = Math.abs(v.rotationDeg - direction * 360 * flips.length) / 90;
  if (v.code !== code) value += 2 + flips.filter((l, i) => v.flips[i]?.letter !== l).length;
  value += v.landing ? LANDING_COST[v.landing] : 6;
  // Rides away standing: at the end, only the skis on the snow and the torso upright.
  const last = result.trajectory![result.trajectory!.length - 1];
  const up = rotate(last.bodies.flat(), C.bodyIndex('torso') * 13 + 3, [0, 1, 0]);
  const skis = [C.bodyIndex('ski_l'), C.bodyIndex('ski_r')];
  const standing = dot(up, [0, 1, 0]) > Math.cos((30 * Math.PI) / 180) && last.touching.length > 0 && last.touching.every((b) => skis.includes(b));
  if (!standing) value += 2;
  const ok = v.code === code && v.landing === 'landed' && standing;
  return { value: ok ? Math.min(0.99, Math.abs(v.rotationDeg - direction * 360 * flips.length) / 1000) : 1 + value, v, notes: `standing ${standing}` };
}

let best = motion.events.map(({ t, action, x, y }) => ({ t, action, x, y }));
let bestScore = score(best);
console.log('start', bestScore.value.toFixed(3), bestScore.v?.summary, bestScore.notes);
let scale = 1;
for (let i = 0; i < iterations && bestScore.value >= 1; i++) {
  if (i % 100 === 99) scale *= 0.6;
  const trial = perturbPresses(best, scale, {
    // Times move within the spread of where they are (a t = 0 press stays there); x and y anywhere.
    range: (k, key) => (key !== 't' ? [0, 1] : best[k].t === 0 ? null : [Math.max(0.02, best[k].t - spread), best[k].t + spread]),
    keep: 0.5,
    random,
    onStep,
  });
  const s = score(trial);
  if (s.value < bestScore.value) {
    best = trial;
    bestScore = s;
    console.log(i, s.value.toFixed(3), s.v?.summary, s.notes);
  }
}
const out = values.out ?? values.from;
writeFileSync(out, serializeMotion({ ...motion, events: best }));
console.log('best', bestScore.value.toFixed(3), bestScore.v?.summary, JSON.stringify(best));
