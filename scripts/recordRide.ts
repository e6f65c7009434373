// Records a ride preset with the scripted player (scripts/ridePlayer.ts) on a gamepad terrain: the
// result is a motion file of palette events and recorded controls that `npx airtime sim` and the
// page replay to the same bits. Not part of the app: how the shipped ride presets were made.
//   npx tsx scripts/recordRide.ts <scene id> <out.json> [seconds] [player.json]
// player.json holds the player's options (ridePlayer.ts's PlayerOptions, less `seconds`; `from` is
// a motion file's path), e.g. {"from": "public/models/motions/ride-ramps.json", "fromT": 30,
// "tricks": [{"at": 255, "spin": 0.8}]}. The shipped presets' options are in scripts/rides/.
import { readFileSync, writeFileSync } from 'node:fs';
import { loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { parseMotion, serializeMotion, type Motion } from '../web/src/model/motion';
import { loadModuleNode } from '../web/src/sim/loadModuleNode';
import { runMotion } from '../web/src/sim/runMotion';
import { SimCore } from '../web/src/sim/SimCore';
import { judgeRun, sportOf } from '../web/src/sports';
import { ride, type PlayerOptions } from './ridePlayer';

const [sceneId, out, secondsArg, optionsFile] = process.argv.slice(2);
if (!sceneId || !out) throw new Error('usage: recordRide.ts <scene id> <out.json> [seconds] [player.json]');
const seconds = Number(secondsArg ?? 40);
type PlayerFile = Omit<PlayerOptions, 'from' | 'seconds'> & { from?: string; name?: string };
const raw: PlayerFile = optionsFile ? (JSON.parse(readFileSync(optionsFile, 'utf8')) as PlayerFile) : {};
const options: PlayerOptions = { ...raw, seconds, from: raw.from ? parseMotion(raw.from, readFileSync(raw.from, 'utf8')) : undefined };
const bundle = await loadSceneBundle(nodeReader, sceneId);
const core = new SimCore(await loadModuleNode(), bundle);
const take = ride(core, options);
const motion: Motion = {
  scene: sceneId, name: raw.name ?? `${sceneId} ride`, duration: Number((take.length * core.dt).toFixed(3)), events: [...take.eventList],
  controls: take.player.controls.toJson(bundle.palette.channels.map((c) => c.id)),
};
writeFileSync(out, serializeMotion(motion));
const replay = runMotion(new SimCore(await loadModuleNode(), bundle), motion, { trajectory: true });
const verdict = judgeRun(bundle, replay);
console.log(JSON.stringify({ out, caught: core.edge()?.caughtAt ?? null, steps: take.length, live: take.summaryNow().stateHash, replay: replay.stateHash, changes: take.player.controls.length, verdict: verdict && sportOf(bundle)!.toJson(verdict) }));
