// Playback pacing: wall time x speed becomes take time, a step request at a time, and a slow frame
// slows playback down instead of piling up a backlog.
import { describe, expect, it } from 'vitest';
import { MAX_BACKLOG_WALL, PlaybackClock, SPEEDS } from '../web/src/app/PlaybackClock';

const DT = 0.002;

/** Runs the clock for `seconds` of wall time at 60 frames a second; returns the take time stepped. */
function play(clock: PlaybackClock, seconds: number, fps = 60, start = 0): number {
  let steps = 0;
  const frames = Math.round(seconds * fps);
  for (let f = 0; f <= frames; f++) steps += clock.tick(start + (f * 1000) / fps, true, true);
  return steps * DT;
}

describe('the playback clock', () => {
  it('at 1x the take advances with the wall clock', () => {
    expect(play(new PlaybackClock(DT), 10)).toBeCloseTo(10, 1);
  });

  it('at 0.25x it advances a quarter as fast, and at 0.1x a tenth', () => {
    const quarter = new PlaybackClock(DT);
    expect(quarter.setSpeed(0.25)).toBe(true);
    expect(play(quarter, 10)).toBeCloseTo(2.5, 1);
    const tenth = new PlaybackClock(DT);
    tenth.setSpeed(0.1);
    expect(play(tenth, 10)).toBeCloseTo(1, 1);
  });

  it('only the speeds of the speed list are taken', () => {
    const clock = new PlaybackClock(DT);
    expect(clock.setSpeed(3)).toBe(false);
    expect(clock.setSpeed(0.3)).toBe(false);
    expect(clock.speed).toBe(1);
    for (const s of SPEEDS) expect(clock.setSpeed(s) && clock.speed).toBe(s);
  });

  it('paused, nothing advances; playing again does not jump by the pause', () => {
    const clock = new PlaybackClock(DT);
    play(clock, 1);
    for (let f = 0; f < 300; f++) expect(clock.tick(1000 + f * 16, false, true)).toBe(0);
    const t = clock.tick(1000 + 300 * 16, true, true) * DT;
    expect(t).toBeLessThanOrEqual(0.1 + DT);
  });

  it('while a step request is in flight none is sent; the time owed is sent with the next one', () => {
    const clock = new PlaybackClock(DT);
    clock.tick(0, true, true);
    expect(clock.tick(16, true, false)).toBe(0);
    expect(clock.tick(32, true, false)).toBe(0);
    expect(clock.tick(48, true, true)).toBe(24); // 48 ms of take time, in one request
  });

  it('a long stall (a hidden tab) is capped: the take never runs ahead of the clamp', () => {
    const clock = new PlaybackClock(DT);
    clock.tick(0, true, true);
    const n = clock.tick(30_000, true, true);
    expect(n * DT).toBeLessThanOrEqual(0.1 + 1e-9);
    // The backlog, too, is capped while requests are held back.
    const slow = new PlaybackClock(DT);
    slow.tick(0, true, true);
    for (let f = 1; f <= 100; f++) slow.tick(f * 100, true, false);
    expect(slow.tick(10_100, true, true) * DT).toBeLessThanOrEqual(MAX_BACKLOG_WALL + DT + 1e-9);
  });
});
