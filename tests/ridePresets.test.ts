// The gamepad snowboarder's presets (the item 5): a recorded run on each terrain, 30 s or
// more of recorded controls with at least one jump, played in Node from the shipped file as the
// gallery and `airtime sim` play it. Each is judged as the code the index gives it, lands every
// jump and does not fall, and the ramps run holds a grab. The take, driven live over the same controls, reaches the replay's hash;
// and the file is what scripts/recordRide.ts records from the player's options in scripts/rides/.
import { describe, expect, it } from 'vitest';
import { loadIndex, loadSceneBundle } from '../web/src/model/bundle';
import { controlTrackOf } from '../web/src/model/motion';
import { nodeReader } from '../web/src/model/nodeReader';
import { loadModuleNode } from '../web/src/sim/loadModuleNode';
import { durationSteps, runMotion } from '../web/src/sim/runMotion';
import { SimCore } from '../web/src/sim/SimCore';
import { Take } from '../web/src/sim/Take';
import { judgeRun, judgeTake } from '../web/src/sports';
import type { RideVerdict } from '../web/src/sports/ride/rideJudge';
import { loadMotion } from './helpers';
import { readFileSync } from 'node:fs';
import { ride } from '../scripts/ridePlayer';

const index = await loadIndex(nodeReader);
const presets = index.motions.filter((m) => m.scene.startsWith('ride-'));

describe('the ride presets', () => {
  it('are one per terrain', () => {
    expect(presets.map((p) => p.scene).sort()).toEqual(['ride-dropoff', 'ride-flags', 'ride-ramps']);
  });

  for (const p of presets) {
    it(`${p.scene}: ${p.name}, judged ${p.code}, every jump landed, no fall`, async () => {
      const bundle = await loadSceneBundle(nodeReader, p.scene);
      const motion = loadMotion(p.file);
      expect(motion.duration).toBeGreaterThanOrEqual(30);
      expect(controlTrackOf(p.file, motion, bundle.palette).length).toBeGreaterThan(100);
      const run = runMotion(new SimCore(await loadModuleNode(), bundle), motion, { trajectory: true });
      const v = judgeRun(bundle, run) as RideVerdict;
      expect(v.code).toBe(p.code);
      expect(v.jumps.length).toBeGreaterThanOrEqual(1);
      for (const j of v.jumps) expect(j.landing, `${j.name} at ${j.takeoffTime.toFixed(1)} s`).toMatch(/riding away|hand drag/);
      expect(v.fall).toBeNull();
      // The ramps run grabs: a mute held for more than a quarter of a second, landed.
      if (p.scene === 'ride-ramps') expect(v.jumps.some((j) => j.grab !== null && j.grab.holdTime >= 0.25)).toBe(true);
      // The page's take replays the same controls step by step to the same state.
      const core = new SimCore(await loadModuleNode(), bundle);
      const take = new Take(core, durationSteps(core, motion));
      take.player.setControls(controlTrackOf(p.file, motion, bundle.palette));
      take.rewind(motion.events, true);
      while (!take.finished) take.advance(500);
      expect(take.summaryNow().stateHash).toBe(run.stateHash);
      expect((judgeTake(take) as RideVerdict).code).toBe(p.code);
    }, 60_000);

    it(`${p.scene}: is what the scripted player records from scripts/rides/${p.scene}.json`, async () => {
      const bundle = await loadSceneBundle(nodeReader, p.scene);
      const motion = loadMotion(p.file);
      const options = JSON.parse(readFileSync(`scripts/rides/${p.scene}.json`, 'utf8'));
      expect(options.name).toBe(motion.name);
      const take = ride(new SimCore(await loadModuleNode(), bundle), { ...options, seconds: motion.duration });
      expect(take.eventList).toEqual(motion.events);
      expect(take.player.controls.toJson(bundle.palette.channels.map((c) => c.id))).toEqual(motion.controls);
    }, 60_000);
  }
});
