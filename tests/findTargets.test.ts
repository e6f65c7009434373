// The sports' "find me a …" targets (sports/*/find.ts): a preset's own verdict scores below 1 for its
// code and 1 or more for any other, and the search starts from the nearest preset.
import { describe, expect, it } from 'vitest';
import { loadIndex, loadSceneBundle } from '../web/src/model/bundle';
import { nodeReader } from '../web/src/model/nodeReader';
import { runMotion } from '../web/src/sim/runMotion';
import { judgeRun, sportOf } from '../web/src/sports';
import { scenePresets } from '../web/src/sports/find';
import { loadMotion, newCore } from './helpers';
import { halfpipe } from '../web/src/sports/halfpipe';
import type { HalfpipeVerdict } from '../web/src/sports/halfpipe/halfpipeJudge';

describe('find targets', async () => {
  const index = await loadIndex(nodeReader);
  const presetsOf = (scene: string) => scenePresets(nodeReader, index, scene);

  for (const [scene, file, own, other, unknown] of [
    ['platform-5m', 'motions/dive-205c.json', '205C', '205B', 'bLTL'],
    ['aerials-site', 'motions/aerial-bL.json', 'bL', 'bTT', '205C'],
  ] as const) {
    it(`${scene}: ${own}'s preset is ${own} and not ${other}; ${unknown} is not this sport's`, async () => {
      const bundle = await loadSceneBundle(nodeReader, scene, index);
      const sport = sportOf(bundle)!;
      const verdict = judgeRun(bundle, runMotion(await newCore(bundle), loadMotion(file), { trajectory: true }));
      expect(sport.findTarget!(own)!.score(verdict as never)).toBeLessThan(1);
      expect(sport.findTarget!(other)!.score(verdict as never)).toBeGreaterThanOrEqual(1);
      expect(sport.findTarget!(unknown)).toBeNull();
    });
  }

  it('start from the nearest preset: a dive of the same group and somersaults, its tucks made pikes', async () => {
    const presets = await presetsOf('platform-5m');
    const bundle = await loadSceneBundle(nodeReader, 'platform-5m', index);
    const [seed, ...others] = sportOf(bundle)!.findTarget!('205B')!.seed(presets);
    expect(others).toEqual([]);
    const from205C = presets.find((p) => p.code === '205C')!.motion;
    expect(seed.events.map((e) => e.t)).toEqual(from205C.events.map((e) => e.t));
    expect(seed.events.map((e) => e.action)).toEqual(from205C.events.map((e) => (e.action === 'tuck' ? 'pike' : e.action)));
    const jumps = await presetsOf('aerials-site');
    const aerials = sportOf(await loadSceneBundle(nodeReader, 'aerials-site', index))!;
    const jumpSeeds = aerials.findTarget!('bTTT')!.seed(jumps);
    expect(jumpSeeds).toHaveLength(1);
    expect(jumpSeeds[0].events).toEqual(jumps.find((p) => p.code === 'bTT')!.motion.events);
  });
});

describe('the half-pipe find target', () => {
  const target = (code: string) => halfpipe.findTarget!(code)!;
  const hit = (over: Partial<HalfpipeVerdict>): HalfpipeVerdict => ({
    code: 'bs360', name: 'backside 360', summary: '', takeoffTime: 5, touchdownTime: 6.2, airtime: 1.2, amplitude: 1.5, wall: 'backside',
    spinDeg: 360, spinExactDeg: 362, direction: 'backside', alleyOop: false, grab: null, landing: 'riding away', caughtEdge: null,
    landingRollDeg: 2, touchdownMisalignmentDeg: 8, ...over,
  });
  const indy = { hand: 'rear', side: 'right', zone: 'toe', name: 'indy', start: 5.3, holdTime: 0.4 } satisfies HalfpipeVerdict['grab'];

  it('scores the hit it names, ridden away, below 1, and every other run 1 or more', () => {
    expect(target('bs360').score(hit({}))).toBeLessThan(1);
    expect(target('bs360').score(hit({ landing: 'fall' }))).toBeGreaterThanOrEqual(1);
    expect(target('bs360-indy').score(hit({}))).toBeGreaterThanOrEqual(1);
    expect(target('bs360-indy').score(hit({ code: 'bs360-indy', grab: indy }))).toBeLessThan(1);
    expect(target('bs0').score(hit({}))).toBeGreaterThanOrEqual(1);
    expect(target('bs360').score(null)).toBe(100);
    expect(halfpipe.findTarget!('205C')).toBeNull();
  });

  it('is nearer as the run comes closer: a 180 is nearer a 360 than a straight air, a landed one nearer than a fall', () => {
    const t = target('bs360');
    const straight = t.score(hit({ code: 'bs0', spinDeg: 0, spinExactDeg: 10 }));
    const half = t.score(hit({ code: 'bs180', spinDeg: 180, spinExactDeg: 175 }));
    expect(half).toBeLessThan(straight);
    expect(t.score(hit({ code: 'bs180', spinDeg: 180, spinExactDeg: 175, landing: 'fall' }))).toBeGreaterThan(half);
  });

  it('starts from the nearest preset, its grab made the code\'s: grab back for a melon, a landing press for a straight air', () => {
    const motion = (events: { t: number; action: string }[]) => ({ scene: 'halfpipe-18ft', name: 'p', events: events.map((e) => ({ ...e, x: 0.5, y: 0.5 })) }) as never;
    const presets = [
      { code: 'bs0-indy', motion: motion([{ t: 0.5, action: 'crouch-left' }, { t: 6, action: 'takeoff' }, { t: 6.4, action: 'grab-front' }, { t: 7.2, action: 'landing' }]) },
      { code: 'bs360', motion: motion([{ t: 0.5, action: 'crouch-left' }, { t: 6, action: 'takeoff' }, { t: 7.2, action: 'landing' }]) },
    ];
    const actions = (code: string) => target(code).seed(presets).map((m) => m.events.map((e) => e.action));
    expect(actions('bs0-melon')).toEqual([['crouch-left', 'takeoff', 'grab-back', 'landing']]);
    expect(actions('bs0')).toEqual([['crouch-left', 'takeoff', 'landing', 'landing']]);
    expect(actions('bs360-indy')).toEqual([['crouch-left', 'takeoff', 'grab-front', 'landing']]);
    expect(target('bs360').seed(presets).map((m) => m.events)).toEqual([(presets[1].motion as { events: unknown[] }).events]);
    expect(target('bs0').seed([])).toEqual([]);
    // Two presets as near (a straight air from either grab): both are starts, in the presets' order.
    const melon = { code: 'bs0-melon', motion: motion([{ t: 0.5, action: 'crouch-right' }, { t: 6, action: 'takeoff' }, { t: 6.4, action: 'grab-back' }, { t: 7.2, action: 'landing' }]) };
    expect(target('bs0').seed([...presets, melon]).map((m) => m.events[0].action)).toEqual(['crouch-left', 'crouch-right']);
  });
});
