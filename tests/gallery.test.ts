// The gallery's order and reading of codes, through each preset's sport module.
import { describe, expect, it } from 'vitest';
import { sportById } from '../web/src/sports';
import { galleryItems, type GalleryEntry } from '../web/src/ui/Gallery';

const entry = (code: string, scene: string, index: number): GalleryEntry => ({ index, file: `${code}.json`, code, name: code, scene });
const SPORT: Record<string, string> = { 'platform-5m': 'diving', 'aerials-site': 'aerials' };
const read = (e: GalleryEntry) => (e.code ? sportById(SPORT[e.scene])?.readCode(e.code) : undefined);

describe('the preset gallery', () => {
  it('lists the dives by group and number, then the jumps by flips, each titled by its sport', () => {
    const items = galleryItems([
      entry('bTT', 'aerials-site', 0), entry('201B', 'platform-5m', 1), entry('bL', 'aerials-site', 2),
      entry('5132D', 'platform-5m', 3), entry('101b', 'platform-5m', 4), entry('fTT', 'aerials-site', 5),
    ], read);
    expect(items.map((i) => i.code)).toEqual(['101B', '201B', '5132D', 'bL', 'bTT', 'fTT']);
    expect(items.map((i) => i.group)).toEqual(['forward', 'back', 'twisting', 'aerials, 1 flip', 'aerials, 2 flips', 'aerials, 2 flips']);
    expect(items[0].title).toBe('forward dive pike');
    expect(items[0].dd).toBe(1.3);
    expect(items[4].title).toBe('back tuck-tuck');
    expect(items[4].dd).toBe(2.55);
    expect(items[5].dd).toBeUndefined();
  });

  it('splits a sport\'s groups by scene when its presets come from several scenes', () => {
    const SCENE_SPORT: Record<string, string> = { ...SPORT, 'aerials-water-ramp': 'aerials' };
    const readAny = (e: GalleryEntry) => (e.code ? sportById(SCENE_SPORT[e.scene])?.readCode(e.code) : undefined);
    const named = (code: string, scene: string, index: number, sceneName: string) => ({ ...entry(code, scene, index), sceneName });
    const items = galleryItems([
      named('bTT', 'aerials-site', 0, 'Aerials site'), named('bL', 'aerials-water-ramp', 1, 'Aerials water ramp'),
      named('101B', 'platform-5m', 2, '5 m platform'), named('bL', 'aerials-site', 3, 'Aerials site'),
    ], readAny);
    expect(items.map((i) => [i.code, i.group])).toEqual([
      ['101B', 'forward'],
      ['bL', 'aerials, 1 flip · Aerials site'], ['bTT', 'aerials, 2 flips · Aerials site'],
      ['bL', 'aerials, 1 flip · Aerials water ramp'],
    ]);
  });

  it('keeps a code its sport cannot read under its own name, last', () => {
    const items = galleryItems([entry('bX', 'aerials-site', 0), entry('101A', 'platform-5m', 1)], read);
    expect(items.map((i) => [i.code, i.title, i.group])).toEqual([['101A', 'forward dive straight', 'forward'], ['bX', 'bX', 'other']]);
  });
});
