// The paper's platform dives (section 3.4) and every other preset in the index: each one,
// simulated in Node on the real .wasm, is judged as its own number and letter, enters head first
// within 15 degrees of vertical with the arms overhead, keeps angular momentum within 1 % and
// falls at g through its free flight, and no two of its segments pass into each other.
import { describe, expect, it } from 'vitest';
import { armLineAtHeadEntry, auditFlight, deepestSelfOverlap } from '../web/src/analysis/flightAudit';
import { angleBetween, rotate } from '../web/src/analysis/geometry';
import { judgeRun } from '../web/src/sports/diving/judgeRun';
import { loadIndex } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { durationSteps, runMotion } from '../web/src/sim/runMotion';
import { Take } from '../web/src/sim/Take';
import { loadMotion, newCore, platformBundle } from './helpers';
import { judgeTake } from '../web/src/sports';

const PAPER_DIVES = [
  '101A', '101B', '101C', '103B', '103C', '105B', '107C',
  '201A', '201B', '201C', '203B', '203C', '205C',
  '301A', '301B', '301C', '303B', '303C', '305C',
  '401A', '401B', '401C', '403B', '403C', '405B', '405C', '407C',
  '5132D',
];
/** The paper's dives this character cannot reach since its physics were made true (self-collision,
 *  the true joint-angle readout): 303B needs a backward angular momentum of about 55 kg m²/s where
 *  its reverse take-off reaches about 36, and 407C needs about 70 where its inward take-off reaches
 *  about 61 and leaves no time to extend. They are out of the gallery until a stronger take-off
 *  reaches them (README, "The presets and the dive judge"). */
const NOT_REACHED = ['303B', '407C'];
const SHIPPED = PAPER_DIVES.filter((code) => !NOT_REACHED.includes(code));

/** Deepest overlap allowed between segments no joint connects: the give of soft contact. */
const MAX_SELF_OVERLAP = 0.005;
/** Each arm against the trunk as the head enters: hands together overhead is about 19 degrees; the
 *  authoring search aimed at 30. */
const MAX_ARM_LINE_DEG = 32;
/** The hands' gap as the head enters, between the forearm ends (touching is 8 cm; authoring aimed at 14). */
const MAX_HAND_GAP = 0.2;

describe('the paper\'s platform dives', async () => {
  const bundle = await platformBundle();
  const core = await newCore(bundle);
  const index = await loadIndex(nodeReader);
  const presets = index.motions.filter((m) => m.scene === 'platform-5m');

  it('are all in the index under their codes', () => {
    const listed = presets.filter((m) => m.code).map((m) => m.code);
    expect(listed.sort()).toEqual([...SHIPPED].sort());
    for (const code of SHIPPED) expect(index.motions.find((m) => m.code === code)!.file).toBe(`motions/dive-${code.toLowerCase()}.json`);
  });

  for (const preset of presets) {
    const code = preset.code!;
    describe(code, () => {
      const motion = loadMotion(preset.file);
      const result = runMotion(core, motion, { trajectory: true });
      const frames = result.trajectory!;
      const verdict = judgeRun(bundle, result)!;

      it('is made of palette events and judged as its code, head first within 15 degrees', () => {
        const palette = new Set(bundle.palette.actions.map((a) => a.id));
        for (const e of motion.events) expect(palette.has(e.action)).toBe(true);
        expect(result.blownUp).toBe(false);
        expect(verdict.code).toBe(code);
        expect(verdict.dd).toBeDefined();
        expect(verdict.entry!.headFirst).toBe(true);
        expect(verdict.entry!.angleDeg).toBeLessThan(15);
        expect(result.entry!.submerged).toBeDefined();
      });

      it('keeps angular momentum within 1 % and falls at g within 1 % in its free flight', () => {
        const flight = auditFlight(bundle.character, frames, bundle.scene.water!.surfaceY)!;
        expect(flight.seconds).toBeGreaterThan(0.5);
        expect(flight.momentum).toBeGreaterThan(5); // it rotates: a real test, not 0 == 0
        expect(flight.momentumDrift).toBeLessThan(0.01);
        expect(Math.abs(flight.fall / 9.81 - 1)).toBeLessThan(0.01);
        expect(flight.horizontalDrift).toBeLessThan(0.01);
      });

      it('never passes one segment into another', () => {
        const overlap = deepestSelfOverlap(bundle.character, frames);
        expect(overlap.depth, `${overlap.pair?.join(' into ')} at ${overlap.t} s`).toBeLessThan(MAX_SELF_OVERLAP);
      });

      it('enters with the arms locked overhead and the hands together', () => {
        const arms = armLineAtHeadEntry(bundle.character, frames, bundle.scene.water!.surfaceY, {
          torso: 'torso', head: 'head', upperArms: ['upper_arm_l', 'upper_arm_r'], forearms: ['forearm_l', 'forearm_r'],
        })!;
        expect(Math.max(arms.leftDeg, arms.rightDeg)).toBeLessThan(MAX_ARM_LINE_DEG);
        expect(arms.handGap, 'hands together').toBeLessThan(MAX_HAND_GAP);
      });

      it('is judged the same from the page\'s take', () => {
        const take = new Take(core, durationSteps(core, motion));
        const t = take.simulate(motion.events);
        expect(t.stateHash).toBe(result.stateHash);
        expect(judgeTake(take)).toEqual(verdict);
      });
    });
  }

  it('101A takes off with the legs extended and holds the body straight', () => {
    const result = runMotion(core, loadMotion('motions/dive-101a.json'), { trajectory: true });
    const verdict = judgeRun(bundle, result)!;
    const frame = result.trajectory!.find((f) => f.t >= verdict.takeoffTime - 1e-9)!;
    const pose = frame.bodies.flat();
    const down = (name: string) => rotate(pose, bundle.character.bodyIndex(name) * 13 + 3, [0, -1, 0]);
    for (const side of ['l', 'r']) {
      expect(angleBetween(down(`thigh_${side}`), down(`shank_${side}`)) * 180 / Math.PI).toBeLessThan(25);
      expect(angleBetween(down('torso'), down(`thigh_${side}`)) * 180 / Math.PI).toBeLessThan(25);
    }
    expect(verdict.held.straightShare).toBeGreaterThan(0.75);
  });
});
