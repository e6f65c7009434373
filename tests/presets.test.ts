// The paper's 28 platform dives (section 3.4): each preset, simulated in Node on the real .wasm,
// is judged as its own number and letter, enters head first, within 15 degrees of vertical.
import { describe, expect, it } from 'vitest';
import { judgeRun } from '../web/src/judge/judgeRun';
import { loadIndex } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { durationSteps, runMotion } from '../web/src/sim/runMotion';
import { Take } from '../web/src/sim/Take';
import { loadMotion, newCore, platformBundle } from './helpers';

const PAPER_DIVES = [
  '101A', '101B', '101C', '103B', '103C', '105B', '107C',
  '201A', '201B', '201C', '203B', '203C', '205C',
  '301A', '301B', '301C', '303B', '303C', '305C',
  '401A', '401B', '401C', '403B', '403C', '405B', '405C', '407C',
  '5132D',
];

describe('the paper\'s platform dives', async () => {
  const bundle = await platformBundle();
  const core = await newCore(bundle);
  const index = await loadIndex(nodeReader);

  it('are all in the index under their codes', () => {
    const listed = index.motions.filter((m) => m.scene === 'platform-5m' && m.code).map((m) => m.code);
    expect(listed.sort()).toEqual([...PAPER_DIVES].sort());
    for (const code of PAPER_DIVES) expect(index.motions.find((m) => m.code === code)!.file).toBe(`motions/dive-${code.toLowerCase()}.json`);
  });

  for (const code of PAPER_DIVES) {
    it(`${code} is judged ${code}, head first within 15 degrees`, () => {
      const motion = loadMotion(`motions/dive-${code.toLowerCase()}.json`);
      const palette = new Set(bundle.palette.actions.map((a) => a.id));
      for (const e of motion.events) expect(palette.has(e.action)).toBe(true);
      const result = runMotion(core, motion, { trajectory: true });
      expect(result.blownUp).toBe(false);
      const verdict = judgeRun(bundle, result)!;
      expect(verdict.code).toBe(code);
      expect(verdict.entry!.headFirst).toBe(true);
      expect(verdict.entry!.angleDeg).toBeLessThan(15);
      expect(result.entry!.submerged).toBeDefined();
      // The page judges from its take (every step's pose); it must agree with the CLI.
      const take = new Take(core, durationSteps(core, motion));
      const t = take.simulate(motion.events);
      expect(t.stateHash).toBe(result.stateHash);
      expect(take.judge()!.code).toBe(code);
    });
  }
});
