// The sport-neutral code never names a sport: the core, the data readers, the simulation's
// TypeScript face, the workers, the page, the analysis and the CLI leave diving (and every other
// sport) to its module under web/src/sports/. What remains sport-shaped there is data (a scene's
// water, a sensor) that any sport may use.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = new URL('..', import.meta.url).pathname;
const GENERIC = ['web/src', 'wasm/src', 'wasm/include'];
const SPORT_WORDS = /\b(dives?|divers?|diving|fina|platforms?|aerials?|skiers?|snowboard(er|ing)?s?|half-?pipe)\b/i;

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return path.endsWith(join('web', 'src', 'sports')) || name === 'generated' ? [] : files(path);
    return /\.(ts|cpp|h|html)$/.test(name) ? [path] : [];
  });
}

describe('the sport-neutral code', () => {
  it('names no sport outside web/src/sports/', () => {
    const hits: string[] = [];
    for (const dir of GENERIC)
      for (const file of files(join(ROOT, dir)))
        readFileSync(file, 'utf8').split('\n').forEach((line, i) => {
          if (SPORT_WORDS.test(line)) hits.push(`${relative(ROOT, file)}:${i + 1}: ${line.trim()}`);
        });
    expect(hits).toEqual([]);
  });

  it('would notice one', () => {
    expect(SPORT_WORDS.test('// the dive judge')).toBe(true);
    expect(SPORT_WORDS.test("import { x } from '../sports/diving/judgeRun';")).toBe(true);
    expect(SPORT_WORDS.test('const surface = water.surfaceY;')).toBe(false);
  });
});
