// The pace meter: a page that cannot keep the asked pace is told so (and offered slow motion).
import { describe, expect, it } from 'vitest';
import { PaceMeter } from '../web/src/app/PaceMeter';

function play(meter: PaceMeter, seconds: number, simPerWall: number, speed = 1) {
  let sim = 0;
  for (let ms = 0; ms <= seconds * 1000; ms += 16) meter.tick(ms, (sim = (ms / 1000) * simPerWall * speed), speed, true);
  return sim;
}

describe('the pace meter', () => {
  it('says nothing before a window has passed, and nothing when playback keeps up', () => {
    const m = new PaceMeter();
    play(m, 1, 1);
    expect(m.ratio).toBeNaN();
    expect(m.behind).toBe(false);
    play(new PaceMeter(), 3, 1);
    const on = new PaceMeter();
    play(on, 5, 0.98);
    expect(on.ratio).toBeCloseTo(0.98, 2);
    expect(on.behind).toBe(false);
  });

  it('notices a machine playing at 43 % of real time, and at half the asked half speed', () => {
    const slow = new PaceMeter();
    play(slow, 5, 0.43);
    expect(slow.ratio).toBeCloseTo(0.43, 2);
    expect(slow.behind).toBe(true);
    const half = new PaceMeter();
    play(half, 9, 0.5, 0.5);
    expect(half.behind).toBe(true);
    // At a quarter speed that machine keeps up.
    const quarter = new PaceMeter();
    play(quarter, 12, 1, 0.25);
    expect(quarter.behind).toBe(false);
  });

  it('starts over after a pause or a seek back', () => {
    const m = new PaceMeter();
    play(m, 5, 0.4);
    expect(m.behind).toBe(true);
    m.tick(6000, 2, 1, false);
    m.tick(6016, 2, 1, true);
    m.tick(6032, 0.5, 1, true); // seek back: ignored
    expect(m.ratio).toBeCloseTo(0.4, 2);
  });
});
