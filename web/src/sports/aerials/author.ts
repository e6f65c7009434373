// Preset authoring aid for aerial jumps: searches the times and (x, y) of a jump's palette events
// until the aerials judge calls it the target code, landed on the skis, and the skier rides away
// standing. It only moves palette events, so what it writes is a motion a user could have pressed.
//   npx tsx web/src/sports/aerials/author.ts --from <motion.json> --code <bLTL> [--iterations n] [--spread s] [--out file] [--loose] [seed]
import { readFileSync, writeFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { dot, rotate } from '../../analysis/geometry';
import { parseJumpCode } from './aerialsJudge';
import { jumpDistance } from './find';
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
  options: {
    from: { type: 'string' }, code: { type: 'string' }, iterations: { type: 'string' }, out: { type: 'string' }, spread: { type: 'string' },
    loose: { type: 'boolean' },
  },
});
if (!values.from || !values.code) throw new Error('usage: sports/aerials/author.ts --from <motion.json> --code <code> [--iterations n] [--spread s] [--out file] [--loose] [seed]');
const motion = parseMotion(values.from, readFileSync(values.from, 'utf8'));
const code = values.code;
const spread = Number(values.spread ?? 0.3);
const iterations = Number(values.iterations ?? 300);
// The judge's "landed" is the authority: only the skis on the snow in the first second after
// touchdown, the torso within AERIALS_RULES.landingOffSkis of the skis' normal at touchdown and no
// more than AERIALS_RULES.landingTurn of somersault in that second. The search is steered by how far
// the verdict's touchdownTiltDeg and landingTurnDeg are past those limits. A clean landing (unless
// --loose) asks the same of the rest of the run: from touchdown to the end only the skis on the snow
// and no flight longer than CLEAN.air seconds (no bounce into another flip after the judged second).
const clean = !values.loose;
const CLEAN = { air: 0.3 } as const;
let seed = Number(positionals[0] ?? 1);
const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);

const bundle = await loadSceneBundle(nodeReader, motion.scene);
const core = new SimCore(await loadModuleNode(), bundle);
const C = bundle.character;
const parsed = parseJumpCode(code);
if (!parsed) throw new Error(`"${code}" is not a jump code (b or f, then 1 to 3 of L, T, P, H, F, Ru, dF)`);
const jump = parsed;
const onStep = (t: number) => Number((Math.round(t / core.dt) * core.dt).toFixed(6));
const torso = C.bodyIndex('torso');
const skis = [C.bodyIndex('ski_l'), C.bodyIndex('ski_r')];

function score(events: MotionEvent[]) {
  const result = runMotion(core, { ...motion, events } as Motion, { trajectory: true });
  const v = judgeAerialsRun(bundle, result);
  if (!v || result.blownUp) return { value: 100, v, notes: 'no flight' };
  const frames = result.trajectory!;
  // The flips against the code's (find.ts's distance, which the page's "find me a …" uses too).
  const distance = jumpDistance(v, jump);
  let value = distance.jump;
  // Rides away standing: at the end, only the skis on the snow and the torso upright.
  const upOf = (f: (typeof frames)[number]) => rotate(f.bodies.flat(), torso * 13 + 3, [0, 1, 0]);
  const last = frames[frames.length - 1];
  const standing = dot(upOf(last), [0, 1, 0]) > Math.cos((30 * Math.PI) / 180) && last.touching.length > 0 && last.touching.every((b) => skis.includes(b));
  if (!standing) value += 2;
  // The judge's own landing terms (they decide "landed" with or without --loose).
  const tilt = v.touchdownTiltDeg ?? 180, turn = v.landingTurnDeg ?? 360;
  value += distance.landing;
  let landedClean = true, notes = `standing ${standing}, touchdown tilt ${tilt.toFixed(0)}°, turn ${turn.toFixed(0)}°`;
  if (clean) {
    let air = 0, run = 0, others = 0;
    for (let k = 1; k < frames.length; k++) {
      const f = frames[k], dt = f.t - frames[k - 1].t;
      if (v.touchdownTime === null || f.t < v.touchdownTime) continue;
      run = f.touching.length === 0 ? run + dt : 0;
      air = Math.max(air, run);
      if (f.touching.some((b) => !skis.includes(b))) others += dt;
    }
    landedClean = air <= CLEAN.air && others === 0;
    value += Math.max(0, air - CLEAN.air) * 2 + Math.min(2, others * 2);
    notes += `, then ${air.toFixed(2)} s up, ${others.toFixed(2)} s other contact`;
  }
  const ok = v.code === code && v.landing === 'landed' && standing && landedClean;
  const rotationOff = Math.abs(v.rotationDeg - (jump.direction === 'b' ? -1 : 1) * 360 * jump.letters.length);
  return { value: ok ? Math.min(0.99, rotationOff / 1000) : 1 + value, v, notes };
}

const out = values.out ?? values.from;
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
    writeFileSync(out, serializeMotion({ ...motion, events: best })); // kept if the search is cut short
  }
}
writeFileSync(out, serializeMotion({ ...motion, events: best }));
console.log('best', bestScore.value.toFixed(3), bestScore.v?.summary, JSON.stringify(best));
