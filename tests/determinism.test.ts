// The determinism contract: the same motion gives the same states bit for bit, and a restored
// snapshot goes on exactly as a run that never stopped.
import { describe, expect, it } from 'vitest';
import { STATE_DOUBLES_PER_BODY } from '../web/src/sim/abi';
import { MotionPlayer } from '../web/src/sim/MotionPlayer';
import { durationSteps, runMotion } from '../web/src/sim/runMotion';
import { loadMotion, newCore, PRESET_DIVE } from './helpers';

describe('determinism', () => {
  it('gives the same final state hash on every run, in one module and in a fresh one', async () => {
    const motion = loadMotion(PRESET_DIVE);
    const a = await newCore();
    const first = runMotion(a, motion);
    const second = runMotion(a, motion);
    const b = await newCore();
    const third = runMotion(b, motion);
    expect(first.stateHash).toMatch(/^[0-9a-f]{16}$/);
    expect(second.stateHash).toBe(first.stateHash);
    expect(third.stateHash).toBe(first.stateHash);
    expect(third.steps).toBe(first.steps);
  });

  it('changes the hash when an event changes by one step', async () => {
    const motion = loadMotion(PRESET_DIVE);
    const core = await newCore();
    const base = runMotion(core, motion).stateHash;
    const moved = structuredClone(motion);
    moved.events[moved.events.length - 1].t += core.dt;
    expect(runMotion(core, moved).stateHash).not.toBe(base);
  });

  it('restores a snapshot and continues bit-identically to an uninterrupted run', async () => {
    const motion = loadMotion(PRESET_DIVE);
    const straight = await newCore();
    const total = durationSteps(straight, motion);
    const through = new MotionPlayer(straight);
    through.start(motion.events);
    const cut = 700; // mid-flight for the preset, with events before and after it
    through.advanceRun(cut, total);
    const snapshot = straight.saveSnapshot();
    through.advanceRun(total, total);
    const expected = new Float64Array(straight.bodyCount * STATE_DOUBLES_PER_BODY);
    straight.readState(expected);

    // Restore into a different module instance that has run something else meanwhile.
    const other = await newCore();
    runMotion(other, motion);
    other.loadSnapshot(snapshot);
    expect(other.stepCount).toBe(cut);
    const resumed = new MotionPlayer(other);
    resumed.resume(motion.events);
    resumed.advanceRun(total, total);
    const actual = new Float64Array(other.bodyCount * STATE_DOUBLES_PER_BODY);
    other.readState(actual);
    expect(other.stepCount).toBe(straight.stepCount);
    expect(Array.from(actual)).toEqual(Array.from(expected));
    expect(other.stateHash()).toBe(straight.stateHash());
  });

  it('restores at any step of a tucked dive (self-contacts, grips) and goes on to the same bits', async () => {
    // The tuck presses the thighs on the torso and the hands grip the shins: every restore point
    // below lands on a different mix of contacts and grips.
    const motion = loadMotion('motions/dive-205c.json');
    const straight = await newCore();
    const reference = runMotion(straight, motion).stateHash;
    const total = durationSteps(straight, motion);
    const cutter = await newCore();
    const resumed = await newCore();
    for (let cut = 100; cut < 1800; cut += 150) {
      const p = new MotionPlayer(cutter);
      p.start(motion.events);
      p.advanceRun(cut, total);
      resumed.loadSnapshot(cutter.saveSnapshot());
      const q = new MotionPlayer(resumed);
      q.resume(motion.events);
      q.advanceRun(total, total);
      expect(resumed.stateHash(), `restored at step ${cut}`).toBe(reference);
    }
  });

  it('rejects a snapshot of another size', async () => {
    const core = await newCore();
    expect(() => core.loadSnapshot(new Uint8Array(10))).toThrow(/snapshot is 10 bytes/);
  });
});

describe('frame 0', () => {
  // A back dive starts with "stand backward" at t = 0, which turns the diver's back to the water.
  const BACK_DIVE = 'motions/dive-201a.json';

  it('is the state after the t = 0 events, in the trajectory, the take and the hash', async () => {
    const { Take } = await import('../web/src/sim/Take');
    const { rotate, dot } = await import('../web/src/analysis/geometry');
    const core = await newCore();
    const motion = loadMotion(BACK_DIVE);
    expect(motion.events[0]).toMatchObject({ t: 0, action: 'stand-backward' });
    const outward = core.bundle.scene.water!.outward;
    const pelvis = core.bundle.character.bodyIndex('pelvis');

    const result = runMotion(core, motion, { trajectory: true });
    const first = result.trajectory![0];
    expect(first.t).toBe(0);
    const facing = rotate(first.bodies[pelvis], 3, [0, 0, 1]);
    expect(dot(facing, outward)).toBeLessThan(-0.99); // back to the water from the first frame

    const take = new Take(core, durationSteps(core, motion));
    take.simulate(motion.events);
    const frame0 = take.frame(0);
    for (let b = 0; b < core.bodyCount; b++)
      for (let i = 0; i < 7; i++) expect(frame0[b * 7 + i]).toBe(Math.fround(first.bodies[b][i]));

    // The state at step 0 holds the events: its hash differs from the bare reset's, and the take's
    // state at step 0 is that same state.
    const atZero = take.stateAt(0);
    const player = new MotionPlayer(core);
    player.start(motion.events);
    const started = core.stateHash();
    core.reset();
    expect(core.stateHash()).not.toBe(started);
    const other = await newCore();
    other.loadSnapshot(atZero);
    expect(other.stateHash()).toBe(started);
  });

  it('shows a placing press made at t = 0 at once', async () => {
    const { Take } = await import('../web/src/sim/Take');
    const core = await newCore();
    const take = new Take(core, 2000);
    take.simulate([]);
    const before = take.frame(0).slice();
    take.press('stand-backward', 0.5, 0.5, 0);
    expect(Array.from(take.frame(0))).not.toEqual(Array.from(before));
  });
});
