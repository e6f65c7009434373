// The test hook (window.__airtime): live, read-only readings of the app's state; lists are copies,
// so a test can never change the take through it; bodies projected to page coordinates.
import { describe, expect, it } from 'vitest';
import { AppState } from '../web/src/app/AppState';
import { testInfo, type InspectableView } from '../web/src/app/TestInfo';
import { TAKE } from './appHarness';

const view = (): InspectableView => ({
  segments: [{ userData: { segment: 'pelvis' }, position: { x: 1, y: 2, z: 3 } }, { userData: { segment: 'torso' }, position: { x: 0, y: 0, z: 0 } }],
  scene: { children: [{ name: 'segment:pelvis', userData: { segment: 'pelvis' } }, { name: 'ground', userData: {} }, { name: 'segment:torso', userData: { segment: 'torso' } }] },
  canvas: { getBoundingClientRect: () => ({ left: 100, top: 50 }) },
  framesRendered: 7,
  ghostVisible: true,
  project: (i) => ({ x: 10 * i, y: 20, visible: true }),
  projectGhost: (i) => ({ x: 10 * i + 3, y: 25, visible: false }),
  view: 'front',
  following: false,
  camera: { position: { x: 4, y: 5, z: 6 } },
});

describe('test hook', () => {
  it('reads the state as it is now', () => {
    const state = new AppState();
    const frames = { time: 0, received: 0 };
    const v = view();
    const t = testInfo({ state, frames, pool: { size: 2 }, view: () => v });
    expect([t.ready, t.playing, t.takeHash, t.busy, t.mode]).toEqual([false, false, null, true, 'normal']);
    state.ready = true;
    state.playing = true;
    state.takeHash = 'abcdabcdabcdabcd';
    state.edits.load(TAKE);
    state.edits.change(TAKE.slice(0, 2), 'delete');
    frames.time = 1.25;
    expect([t.ready, t.playing, t.takeHash, t.busy, t.time, t.undoDepth, t.poolSize]).toEqual([true, true, 'abcdabcdabcdabcd', false, 1.25, 1, 2]);
    expect(t.events).toEqual(TAKE.slice(0, 2));
  });

  it('is read-only: changing what it returns changes nothing in the app', () => {
    const state = new AppState();
    state.edits.load(TAKE);
    const t = testInfo({ state, frames: { time: 0, received: 0 }, pool: { size: 1 }, view: () => null });
    t.events[1].t = 9;
    t.events.pop();
    expect(state.events).toEqual(TAKE);
    expect(Object.isFrozen(t)).toBe(true);
    expect(() => { (t as { playing: boolean }).playing = true; }).toThrow();
    expect(state.playing).toBe(false);
  });

  it('projects a body to page coordinates, the ghost\'s too; unknown bodies or no view give null', () => {
    const shown = view();
    const t = testInfo({ state: new AppState(), frames: { time: 0, received: 0 }, pool: { size: 1 }, view: () => shown });
    expect(t.project('torso')).toEqual({ x: 110, y: 70, visible: true });
    expect(t.projectGhost('torso')).toEqual({ x: 113, y: 75, visible: false });
    expect(t.project('tail')).toBeNull();
    expect(t.bodyPosition('pelvis')).toEqual([1, 2, 3]);
    expect(t.bodyPosition('tail')).toBeNull();
    expect(t.camera).toEqual({ view: 'front', following: false, position: [4, 5, 6] });
    expect([t.segmentCount, t.framesRendered, t.ghostVisible, t.segmentNames(), t.sceneObjectNames]).toEqual([2, 7, true, ['pelvis', 'torso'], ['segment:pelvis', 'ground', 'segment:torso']]);
    const none = testInfo({ state: new AppState(), frames: { time: 0, received: 0 }, pool: { size: 1 }, view: () => null });
    expect([none.project('torso'), none.segmentCount, none.framesRendered, none.ghostVisible, none.sceneObjectNames]).toEqual([null, 0, 0, false, []]);
  });
});
