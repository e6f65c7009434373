// Records a ride preset: a scripted player on a gamepad terrain (scenes ride-*), driving the
// sticks every frame (8 steps, 60 Hz) from what it sees of the rider, as a person would, and
// pressing the buttons; the result is a motion file of palette events and recorded controls that
// `npx airtime sim` and the page replay to the same bits. Not part of the app: how the shipped
// ride presets were made.
//   npx tsx scripts/recordRide.ts <scene id> <out.json> [seconds]
import { writeFileSync } from 'node:fs';
import { loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { serializeMotion, type Motion, type MotionEvent } from '../web/src/model/motion';
import { loadModuleNode } from '../web/src/sim/loadModuleNode';
import { runMotion } from '../web/src/sim/runMotion';
import { SimCore } from '../web/src/sim/SimCore';
import { Take } from '../web/src/sim/Take';
import { judgeRun, sportOf } from '../web/src/sports';

const [sceneId, out, secondsArg] = process.argv.slice(2);
if (!sceneId || !out) throw new Error('usage: recordRide.ts <scene id> <out.json> [seconds]');
const seconds = Number(secondsArg ?? 40);
const bundle = await loadSceneBundle(nodeReader, sceneId);
const core = new SimCore(await loadModuleNode(), bundle);
const take = new Take(core, Math.round(seconds / core.dt));
const start: MotionEvent[] = [{ t: 0, action: 'crouch', x: 0.5, y: 0.5 }];
take.rewind(start, true);
const C = bundle.character;
const P = C.bodyIndex('pelvis');
const state = new Float64Array(core.bodyCount * 13);
const sticks = new Float64Array(bundle.palette.channels.length);
const channel = (id: string) => bundle.palette.channels.findIndex((c) => c.id === id);
const LEAN = channel('lean'), CROUCH = channel('crouch-height'), BEND = channel('bend'), TWIST = channel('twist');
const gates = bundle.scene.course?.gates ?? [];
// Where the player aims across the run at z: the next gate's middle, else the centre line.
const aimAt = (z: number) => {
  const g = gates.find((gate) => gate.left[2] > z - 2);
  return g ? (g.left[0] + g.right[0]) / 2 : 0;
};
// Jumps: an ollie (crouch deep, then spring up) at these run distances, or none.
const ollies = (process.env.OLLIE ?? '').split(',').filter(Boolean).map(Number);
const EXT = Number(process.env.EXT ?? -1), EXT_T = Number(process.env.EXT_T ?? 0.15), LAND = Number(process.env.LAND ?? 0), LAND_T = Number(process.env.LAND_T ?? 1.8), AIR_BEND = Number(process.env.AIR_BEND ?? 0);
const ollieAt = ollies.map(() => -1);
const FRAME = 8;
const GAIN = Number(process.env.GAIN ?? 4), LOOK = Number(process.env.LOOK ?? 12), TOE0 = Number(process.env.TOE0 ?? 0.6), HEEL = Number(process.env.HEEL ?? 0.5);
for (let k = 0; k < take.durationSteps; k += FRAME) {
  core.readState(state);
  const x = state[P * 13], z = state[P * 13 + 2], vx = state[P * 13 + 7], vz = state[P * 13 + 9];
  const t = k * core.dt;
  sticks.fill(0);
  // Steering: the heading the aim asks for (toward the aim point 25 m ahead), against the heading
  // the rider has; heels (-) turn toward +x for a regular rider with the nose down the run.
  const want = Math.atan2(aimAt(z + LOOK) - x, LOOK + 13);
  const have = Math.atan2(vx, Math.max(1, vz));
  // The board answers the toes less than the heels (a toe-side turn needs the stick further over:
  // the ankles have less room that way), so toe commands start beyond a dead band.
  const u = Math.max(-1, Math.min(1, -GAIN * (want - have)));
  if (t > 1.5) sticks[LEAN] = u > 0.02 ? Math.min(1, TOE0 + (1 - TOE0) * u) : HEEL * u;
  // An ollie where the run reaches each given distance: 0.45 s of deep crouch, 0.15 s springing
  // up tall, then a soft crouch to land in; the board is left alone (no lean) until it is down.
  for (let i = 0; i < ollies.length; i++) {
    if (ollieAt[i] < 0 && z > ollies[i]) ollieAt[i] = t;
    const since = ollieAt[i] < 0 ? -1 : t - ollieAt[i];
    if (since < 0 || since > LAND_T) continue;
    sticks[CROUCH] = since < 0.45 ? 1 : since < 0.45 + EXT_T ? EXT : LAND;
    if (since > 0.3) {
      sticks[LEAN] = 0;
      sticks[BEND] = AIR_BEND;
    }
  }
  void TWIST;
  if (process.env.TRACE && k % 250 === 0) console.log(t.toFixed(1), 'x', x.toFixed(2), 'aim', aimAt(z + LOOK).toFixed(1), 'z', z.toFixed(0), 'want', (want * 57.3).toFixed(0), 'have', (have * 57.3).toFixed(0), 'lean', sticks[LEAN].toFixed(2), 'v', Math.hypot(vx, vz).toFixed(1));
  take.drive(sticks);
  take.advance(FRAME);
  if (take.finished) break;
}
const motion: Motion = {
  scene: sceneId, name: process.env.NAME ?? `${sceneId} ride`, duration: Number((take.length * core.dt).toFixed(3)), events: [...take.eventList],
  controls: take.player.controls.toJson(bundle.palette.channels.map((c) => c.id)),
};
writeFileSync(out, serializeMotion(motion));
const replay = runMotion(new SimCore(await loadModuleNode(), bundle), motion, { trajectory: true });
const verdict = judgeRun(bundle, replay);
console.log(JSON.stringify({ out, caught: core.edge()?.caughtAt ?? null, steps: take.length, live: take.summaryNow().stateHash, replay: replay.stateHash, changes: take.player.controls.length, verdict: verdict && sportOf(bundle)!.toJson(verdict) }));
