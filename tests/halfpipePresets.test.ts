// The half-pipe's shipped hits (index.json's motions on a pipe), simulated in Node on the real
// .wasm and judged: each is judged as its code, lands riding away, and rides on with only the board
// on the snow to the end of its run. A preset named after one of the paper's four stunts
// (halfpipe-back-360.json...) must show that stunt, and every preset is made of the palette's six
// buttons alone.
import { describe, expect, it } from 'vitest';
import { loadIndex, loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { runMotion } from '../web/src/sim/runMotion';
import { judgeRun } from '../web/src/sports';
import { HALFPIPE_STUNTS, showsStunt, type HalfpipeVerdict } from '../web/src/sports/halfpipe/halfpipeJudge';
import { loadMotion, newCore } from './helpers';

const index = await loadIndex(nodeReader);
const presets = index.motions.filter((m) => m.scene.startsWith('halfpipe'));
const BUTTONS = ['crouch-left', 'crouch-right', 'grab-front', 'grab-back', 'takeoff', 'landing'];

describe('the half-pipe presets', () => {
  it('are there, each named by its file', () => {
    expect(presets.length).toBeGreaterThan(0);
    // The paper's four stunts, each a preset.
    for (const name of Object.keys(HALFPIPE_STUNTS)) expect(presets.map((p) => p.file)).toContain(`motions/halfpipe-${name}.json`);
    for (const p of presets) expect(p.file).toMatch(/^motions\/halfpipe-[a-z0-9-]+\.json$/);
  });

  for (const preset of presets)
    it(`${preset.file}: judged ${preset.code}, lands riding away and rides on to the end`, async () => {
      const bundle = await loadSceneBundle(nodeReader, preset.scene, index);
      const motion = loadMotion(preset.file);
      for (const e of motion.events) expect(BUTTONS).toContain(e.action);
      expect(motion.controls).toBeUndefined();
      const r = runMotion(await newCore(bundle), motion, { trajectory: true });
      const v = judgeRun(bundle, r) as HalfpipeVerdict | null;
      expect(v).not.toBeNull();
      expect(v!.code).toBe(preset.code);
      expect(v!.landing).toBe('riding away');
      expect(v!.amplitude).toBeGreaterThan(0);
      // After touchdown, nothing but the board touches the snow, to the end of the run (at least 1 s).
      const board = bundle.character.bodyIndex('board');
      const after = r.trajectory!.filter((f) => f.t > v!.touchdownTime!);
      expect(after.length).toBeGreaterThan(100);
      for (const f of after) expect(f.touching.filter((b) => b !== board)).toEqual([]);
      const stunt = HALFPIPE_STUNTS[preset.file.replace(/^motions\/halfpipe-|\.json$/g, '') as keyof typeof HALFPIPE_STUNTS];
      if (stunt) expect(showsStunt(v!, stunt)).toBe(true);
    });
});
