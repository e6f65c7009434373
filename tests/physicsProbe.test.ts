// The page's keeper of the probe track (app/PhysicsProbe.ts): nothing runs while no overlay wants
// it; a finished take is probed once; a take that changes while its probe runs is probed again and
// the older track is never shown; a driven take waits until it is finished.
import { describe, expect, it } from 'vitest';
import type { ProbeTrack } from '../web/src/analysis/probeTrack';
import type { OptimizerPool } from '../web/src/app/OptimizerPool';
import { PhysicsProbe } from '../web/src/app/PhysicsProbe';
import type { Motion } from '../web/src/model/motion';

function setup() {
  const runs: { motion: Motion; resolve: (t: ProbeTrack) => void }[] = [];
  const pool = { probe: (_s: string, _m: string, motion: Motion) => new Promise<ProbeTrack>((resolve) => runs.push({ motion, resolve })) } as unknown as OptimizerPool;
  const shown: (string | null)[] = [];
  let take = 'A';
  const probe = new PhysicsProbe(pool, {
    currentMotion: () => ({ scene: 's', name: take, events: [] }) as Motion,
    modelsBase: '/',
    show: (t) => shown.push(t ? t.stateHash : null),
    say: (m) => { throw new Error(m); },
  });
  const track = (hash: string) => ({ stateHash: hash }) as ProbeTrack;
  const settle = () => new Promise((r) => setTimeout(r, 0));
  return { runs, shown, probe, track, settle, setTake: (t: string) => (take = t) };
}

describe('the probe track keeper', () => {
  it('runs nothing until an overlay wants it, then probes the finished take once', async () => {
    const { runs, shown, probe, track, settle } = setup();
    probe.takeChanged(true);
    expect(runs).toHaveLength(0);
    probe.setWanted(true);
    expect(runs.map((r) => r.motion.name)).toEqual(['A']);
    runs[0].resolve(track('a'));
    await settle();
    expect(shown.at(-1)).toBe('a');
    expect(probe.current?.stateHash).toBe('a');
    probe.setWanted(false);
    probe.setWanted(true);
    expect(runs).toHaveLength(1); // the track is still the take's
  });

  it('drops the track of a take that changed while it ran, and probes the new one after it', async () => {
    const { runs, shown, probe, track, settle, setTake } = setup();
    probe.takeChanged(true);
    probe.setWanted(true);
    setTake('B');
    probe.takeChanged(true);
    expect(runs).toHaveLength(1); // one at a time
    runs[0].resolve(track('a'));
    await settle();
    expect(shown).not.toContain('a');
    expect(runs.map((r) => r.motion.name)).toEqual(['A', 'B']);
    runs[1].resolve(track('b'));
    await settle();
    expect(shown.at(-1)).toBe('b');
  });

  it('waits for a driven take to finish', () => {
    const { runs, probe } = setup();
    probe.setWanted(true);
    probe.takeChanged(false);
    expect(runs).toHaveLength(0);
    probe.takeChanged(true);
    expect(runs).toHaveLength(1);
  });
});
