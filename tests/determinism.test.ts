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
    through.setEvents(motion.events);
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
    resumed.setEvents(motion.events);
    resumed.advanceRun(total, total);
    const actual = new Float64Array(other.bodyCount * STATE_DOUBLES_PER_BODY);
    other.readState(actual);
    expect(other.stepCount).toBe(straight.stepCount);
    expect(Array.from(actual)).toEqual(Array.from(expected));
    expect(other.stateHash()).toBe(straight.stateHash());
  });

  it('rejects a snapshot of another size', async () => {
    const core = await newCore();
    expect(() => core.loadSnapshot(new Uint8Array(10))).toThrow(/snapshot is 10 bytes/);
  });
});
