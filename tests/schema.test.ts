// The published motion schema (schemas/motion.schema.json) and the loader agree: every shipped
// motion passes both, and each broken variant is refused by both.
import { readFileSync } from 'node:fs';
import Ajv2020 from 'ajv/dist/2020';
import { describe, expect, it } from 'vitest';
import { ModelError } from '../web/src/model/check';
import { loadIndex } from '../web/src/model/bundle';
import { parseMotion } from '../web/src/model/motion';
import { nodeReader } from '../web/src/model/nodeReader';

const schema = JSON.parse(readFileSync(new URL('../schemas/motion.schema.json', import.meta.url), 'utf8'));
const validate = new Ajv2020({ allErrors: true }).compile(schema);

const good = JSON.parse(readFileSync(new URL('../public/models/motions/dive-101b.json', import.meta.url), 'utf8'));
const variant = (edit: (d: any) => void) => {
  const d = structuredClone(good);
  edit(d);
  return d;
};

describe('the motion schema', () => {
  it('accepts every shipped motion, as the loader does', async () => {
    const index = await loadIndex(nodeReader);
    for (const m of index.motions) {
      const text = await nodeReader(m.file);
      expect(validate(JSON.parse(text)), `${m.file}: ${JSON.stringify(validate.errors)}`).toBe(true);
      expect(() => parseMotion(m.file, text)).not.toThrow();
    }
  });

  const broken: [string, (d: any) => void][] = [
    ['wrong format', (d) => (d.format = 'airtime-scene')],
    ['future version', (d) => (d.version = 2)],
    ['missing events', (d) => delete d.events],
    ['unknown field', (d) => (d.tempo = 3)],
    ['unknown event field', (d) => (d.events[0].force = [0, 1, 0])],
    ['x above 1', (d) => (d.events[1].x = 1.2)],
    ['negative time', (d) => (d.events[0].t = -1)],
    ['time as text', (d) => (d.events[2].t = '1.5')],
    ['scene id with markup', (d) => (d.scene = '<img src=x>')],
    ['too many events', (d) => (d.events = Array.from({ length: 501 }, () => ({ t: 0, action: 'pike', x: 0, y: 0 })))],
    ['event missing y', (d) => delete d.events[3].y],
  ];
  for (const [what, edit] of broken) {
    it(`refuses a motion with ${what}, as the loader does`, () => {
      const doc = variant(edit);
      expect(validate(doc)).toBe(false);
      expect(() => parseMotion('m.json', JSON.stringify(doc))).toThrow(ModelError);
    });
  }
});
