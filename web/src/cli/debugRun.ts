// Development aid (not shipped in the CLI's help): prints joint angles against targets over a run.
import { readFileSync } from 'node:fs';
import { loadSceneBundle } from '../model/bundle';
import { parseMotion } from '../model/motion';
import { nodeReader } from '../model/nodeReader';
import { loadModuleNode } from '../sim/loadModuleNode';
import { MotionPlayer } from '../sim/MotionPlayer';
import { SimCore } from '../sim/SimCore';

const file = process.argv[2];
const every = Number(process.argv[3] ?? 100);
const only = (process.argv[4] ?? '').split(',').filter(Boolean);
const motion = parseMotion(file, readFileSync(file, 'utf8'));
const bundle = await loadSceneBundle(nodeReader, motion.scene);
const core = new SimCore(await loadModuleNode(), bundle);
const player = new MotionPlayer(core);
player.start(motion.events);
const angles = new Float64Array(core.dofCount), targets = new Float64Array(core.dofCount);
const state = new Float64Array(core.bodyCount * 13), touch = new Int32Array(core.bodyCount);
const total = Math.round((motion.duration ?? bundle.scene.duration) / core.dt);
const deg = (r: number) => (r * 180 / Math.PI).toFixed(0).padStart(4);
while (!player.finished(total)) {
  player.advanceRun(every, total);
  core.readDofs(angles, targets);
  core.readState(state, touch);
  const parts = bundle.character.dofs.map((d, i) => ({ d, i })).filter(({ d }) => only.length === 0 || only.some((o) => d.id.startsWith(o)));
  const foot = state.subarray(11 * 13, 11 * 13 + 3);
  console.log(`t=${core.time.toFixed(2)} footL=(${foot[1].toFixed(2)},${foot[2].toFixed(2)}) ` + parts.map(({ d, i }) => `${d.id}=${deg(angles[i])}/${deg(targets[i])}`).join(' ') + ` touch=${[...touch].map((v, i) => v ? i : -1).filter((v) => v >= 0)}`);
}
console.log(JSON.stringify(core.entryMetrics()));
