// Summer training: the aerials water ramp. The same in-run and kickers as the snow site, on
// plastic matting, into a pool. The judge reads a water landing from the entry alone (the skis in
// first, the torso near upright), the run ends in C++ half a second after the upper body is under
// water, and the timing optimizer's cost is the body axis against upright as it meets the water.
import { describe, expect, it } from 'vitest';
import { angleBetween, rotate } from '../web/src/analysis/geometry';
import { loadIndex, loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { optimizeMotion } from '../web/src/cli/main';
import { runMotion } from '../web/src/sim/runMotion';
import { judgeRun } from '../web/src/sports';
import { judgeAerials, type AerialsBodies, type AerialsVerdict } from '../web/src/sports/aerials/aerialsJudge';
import { loadMotion, newCore } from './helpers';

const DEG = Math.PI / 180;

describe('the aerials water ramp', async () => {
  const bundle = await loadSceneBundle(nodeReader, 'aerials-water-ramp');
  const c = bundle.character;
  const core = await newCore(bundle);
  const index = await loadIndex(nodeReader);
  const presets = index.motions.filter((m) => m.scene === 'aerials-water-ramp');

  it('has presets, each filed under its code', () => {
    expect(presets.length).toBeGreaterThanOrEqual(3);
    for (const p of presets) expect(p.file).toBe(`motions/aerial-water-${p.code}.json`);
  });

  for (const preset of presets) {
    it(`${preset.code}: is judged as its code and enters the pool feet first, the run ending once under water`, () => {
      const motion = loadMotion(preset.file);
      const result = runMotion(core, motion, { trajectory: true });
      const verdict = judgeRun(bundle, result) as AerialsVerdict;
      expect(result.blownUp).toBe(false);
      expect(verdict.code).toBe(preset.code);
      expect(verdict.landing).toBe('landed');
      // The skis (and the feet in their boots) are the first bodies under the surface, with the torso within 30 degrees of upright.
      const frames = result.trajectory!;
      const surface = bundle.scene.water!.surfaceY;
      const entry = frames.findIndex((f) => f.bodies.some((b) => b[1] < surface));
      expect(entry).toBeGreaterThan(0);
      const under = frames[entry].bodies.map((b, i) => (b[1] < surface ? c.bodies[i].name : null)).filter(Boolean);
      expect(under.every((n) => /^(ski|foot)_[lr]$/.test(n!)), under.join(', ')).toBe(true); // the boots are on the skis
      const up = rotate(frames[entry].bodies.flat(), c.bodyIndex('torso') * 13 + 3, [0, 1, 0]);
      expect(angleBetween(up, [0, 1, 0])).toBeLessThan(30 * DEG);
      // Ended by the scene's rule, not by the motion's duration.
      expect(core.runEnded).toBe(true);
      expect(core.submergedTime).toBeGreaterThan(0);
      expect(result.simTime).toBeCloseTo(core.submergedTime + bundle.scene.runEnd!.delay, 6);
    });
  }

  it('bL: the timing optimizer moves the landing press to an entry no worse, whose cost a full run confirms', async () => {
    const motion = loadMotion('motions/aerial-water-bL.json');
    const landing = motion.events.findIndex((e) => e.action === 'landing');
    const { result } = await optimizeMotion(core, motion, landing, 0.3, 9);
    expect(result.previous.cost).not.toBeNull();
    expect(result.best!.cost!).toBeLessThanOrEqual(result.previous.cost!);
    const check = { ...motion, events: motion.events.map((e, i) => (i === landing ? { ...e, t: result.best!.t } : e)) };
    runMotion(core, check);
    expect(((180 - core.entryMetrics().angleAtTouchDeg!) * Math.PI) / 180).toBe(result.best!.cost);
  });
});

describe('the aerials judge, into water', () => {
  // Two bodies are enough for the landing rule: the skis (0) and the torso (1); the rest point at them.
  const B: AerialsBodies = { pelvis: 1, torso: 1, head: 2, thighs: [1, 1], shanks: [1, 1], skis: [0, 0], forearms: [1, 1], upperArms: [1, 1] };
  const STRIDE = 7;
  /** A back flip in the air, then an entry with the torso tilted `tilt` degrees and `first` in the water. */
  function jump(tilt: number, first: number[]) {
    const samples = [];
    const q = (a: number) => [Math.sin(a / 2), 0, 0, Math.cos(a / 2)];
    for (let k = 0; k <= 40; k++) {
      const a = k === 0 ? 0 : k < 40 ? (-2 * Math.PI * k) / 39 : -2 * Math.PI - tilt * DEG;
      const bodies = [0, 0, k * 0.1, ...q(a), 0, 1, k * 0.1, ...q(a), 0, 1.6, k * 0.1, ...q(a)];
      samples.push({ t: k * 0.1, bodies, touching: k === 0 ? [0] : k === 40 ? first : [] });
    }
    return judgeAerials({ samples, stride: STRIDE, bodies: B, into: 'water' })!;
  }

  it('calls a feet-first entry near upright landed, a tilted one a back slap, head first or flat a fall', () => {
    expect(jump(10, [0]).landing).toBe('landed');
    expect(jump(50, [0]).landing).toBe('back slap');
    expect(jump(100, [0]).landing).toBe('fall');
    expect(jump(10, [0, 2]).landing).toBe('fall');
    expect(jump(10, [1]).landing).toBe('fall');
  });
});
