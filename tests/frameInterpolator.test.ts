// The view between the last two frames: smooth between steps, never across a jump, and the buffers
// it lets go go back to the worker (no allocation per frame).
import { describe, expect, it } from 'vitest';
import { FrameInterpolator, type PoseTarget } from '../web/src/app/FrameInterpolator';

function setup() {
  const recycled: Float32Array[] = [];
  const ghosts: Float32Array[] = [];
  const frames = new FrameInterpolator({ recycle: (b) => recycled.push(b), recycleGhost: (b) => ghosts.push(b) });
  const posed: { a: number; b: number; alpha: number; ghost: boolean }[] = [];
  const target: PoseTarget = {
    setPoses: (a, b, alpha) => posed.push({ a: a[0], b: b[0], alpha, ghost: false }),
    setGhostPoses: (a, b, alpha) => posed.push({ a: a[0], b: b[0], alpha, ghost: true }),
  };
  return { frames, recycled, ghosts, posed, target };
}
const pose = (v: number) => new Float32Array([v, 0, 0]);

describe('frame interpolation', () => {
  it('between two steps the playhead and the pose go halfway at half the frame interval', () => {
    const { frames, posed, target } = setup();
    frames.receive(pose(1), null, 0.1, true, 1000);
    frames.receive(pose(2), null, 0.2, false, 1020);
    const alpha = frames.alpha(1030);
    expect(alpha).toBeCloseTo(0.5, 9);
    expect(frames.shownTime(alpha)).toBeCloseTo(0.15, 9);
    frames.pose(target, alpha, false);
    expect(posed).toEqual([{ a: 1, b: 2, alpha: 0.5, ghost: false }]);
    expect(frames.alpha(5000)).toBe(1);
    expect(frames.time).toBe(0.2);
  });

  it('the take time at a key\'s instant: interpolated between frames, then on at the playback speed, capped', () => {
    const { frames } = setup();
    frames.receive(pose(1), null, 0.1, true, 1000);
    frames.receive(pose(2), null, 0.2, false, 1020);
    expect(frames.timeAt(1030, 1, 0.1)).toBeCloseTo(0.15, 9);
    // The view reached the newest frame at 1040 and waits: two presses 8 ms apart still differ.
    const a = frames.timeAt(1050, 0.25, 0.025), b = frames.timeAt(1058, 0.25, 0.025);
    expect(a).toBeCloseTo(0.2 + 0.01 * 0.25, 9);
    expect(b - a).toBeCloseTo(0.008 * 0.25, 9);
    // Never more than the cap past the newest frame, and paused it stays on the frame.
    expect(frames.timeAt(9000, 0.25, 0.025)).toBeCloseTo(0.225, 9);
    expect(frames.timeAt(1058, 0, 0)).toBe(0.2);
  });

  it('a seek is a jump: the view shows the new frame at once, not a blend with the old one', () => {
    const { frames, posed, target } = setup();
    frames.receive(pose(1), null, 0.1, true, 1000);
    frames.receive(pose(2), null, 0.2, false, 1020);
    frames.receive(pose(9), null, 3.0, true, 1025);
    expect(frames.shownTime(frames.alpha(1026))).toBe(3.0);
    frames.pose(target, frames.alpha(1026), false);
    expect(posed.at(-1)).toMatchObject({ a: 9, b: 9 });
  });

  it('an idle paused view is posed once, then left alone until something moves', () => {
    const { frames, posed, target } = setup();
    frames.receive(pose(1), null, 0, true, 0);
    frames.pose(target, 1, false);
    frames.pose(target, 1, false);
    expect(posed).toHaveLength(1);
    frames.invalidate();
    frames.pose(target, 1, false);
    expect(posed).toHaveLength(2);
  });

  it('every buffer it lets go goes back, the ghost\'s to the ghost pool', () => {
    const { frames, recycled, ghosts, posed, target } = setup();
    const a = pose(1), b = pose(2), c = pose(3), g1 = pose(7), g2 = pose(8);
    frames.receive(a, g1, 0.1, true, 0);
    frames.receive(b, g2, 0.2, false, 10);
    frames.receive(c, null, 0.3, false, 20);
    expect(recycled).toEqual([a]);
    expect(ghosts).toEqual([g1, g2]);
    expect(frames.hasGhost).toBe(false);
    frames.pose(target, 1, true);
    expect(posed.some((p) => p.ghost)).toBe(false);
  });
});
