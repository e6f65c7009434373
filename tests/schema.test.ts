// The published schemas (schemas/*.schema.json) are what scripts/schemas.ts writes from the one
// source the loader also checks files with (web/src/model/schema/), and they agree with the
// loader: every shipped model file passes both, and each broken variant is refused by both.
import { readdirSync, readFileSync } from 'node:fs';
import Ajv2020 from 'ajv/dist/2020';
import { describe, expect, it } from 'vitest';
import { ModelError } from '../web/src/model/check';
import { loadIndex, loadSceneBundle } from '../web/src/model/bundle';
import { parseCharacter } from '../web/src/model/character';
import { parseMotion } from '../web/src/model/motion';
import { MODELS_DIR, nodeReader } from '../web/src/model/nodeReader';
import { parsePalette } from '../web/src/model/palette';
import { parseScene } from '../web/src/model/scene';
import { PUBLISHED, schemaText } from '../web/src/model/schema/publish';

const SCHEMAS = new URL('../schemas/', import.meta.url);
const ajv = new Ajv2020({ allErrors: true });
// The schemas' `errorMessage` is ajv-errors' keyword (the loader's wording); plain ajv just accepts it.
ajv.addKeyword({ keyword: 'errorMessage', schemaType: 'string' });
const published = (name: string) => JSON.parse(readFileSync(new URL(name, SCHEMAS), 'utf8'));
const validators = Object.fromEntries(Object.keys(PUBLISHED).map((name) => [name, ajv.compile(published(name))]));

const SCHEMA_OF: Record<string, string> = {
  'airtime-character': 'character.schema.json',
  'airtime-scene': 'scene.schema.json',
  'airtime-palette': 'palette.schema.json',
  'airtime-motion': 'motion.schema.json',
  'airtime-index': 'index.schema.json',
};

/** Every JSON file under public/models/, by its path there. */
function shippedFiles(dir = ''): string[] {
  return readdirSync(MODELS_DIR + dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? shippedFiles(`${dir}${e.name}/`) : e.name.endsWith('.json') ? [`${dir}${e.name}`] : [],
  );
}
const shipped = (path: string) => JSON.parse(readFileSync(MODELS_DIR + path, 'utf8'));

describe('the published schemas', () => {
  it('are exactly what scripts/schemas.ts writes (run npm run schemas after changing a schema)', () => {
    const files = readdirSync(SCHEMAS).filter((f) => f.endsWith('.schema.json')).sort();
    expect(files).toEqual(Object.keys(PUBLISHED).sort());
    for (const name of files) expect(readFileSync(new URL(name, SCHEMAS), 'utf8'), name).toBe(schemaText(name));
  });

  it('are JSON Schema 2020-12 that refuses unknown fields in every object', () => {
    const objects = (s: any, at: string): string[] => {
      if (Array.isArray(s)) return s.flatMap((x, i) => objects(x, `${at}[${i}]`));
      if (s === null || typeof s !== 'object') return [];
      const here = s.type === 'object' && s.additionalProperties !== false && !s.patternProperties ? [at] : [];
      return [...here, ...Object.entries(s).flatMap(([k, v]) => objects(v, `${at}.${k}`))];
    };
    for (const name of Object.keys(PUBLISHED)) {
      expect(published(name).$schema).toBe('https://json-schema.org/draft/2020-12/schema');
      expect(objects(published(name), name)).toEqual([]);
    }
  });

  it('cover every shipped file: each validates against its schema and loads with the loader', async () => {
    const files = shippedFiles();
    expect(files.length).toBeGreaterThan(30);
    const index = await loadIndex(nodeReader);
    for (const path of files) {
      const doc = shipped(path);
      const name = SCHEMA_OF[doc.format];
      expect(name, `${path}: format ${doc.format}`).toBeDefined();
      const validate = validators[name];
      expect(validate(doc), `${path}: ${JSON.stringify(validate.errors)}`).toBe(true);
      const text = readFileSync(MODELS_DIR + path, 'utf8');
      if (doc.format === 'airtime-character') parseCharacter(path, text);
      else if (doc.format === 'airtime-motion') parseMotion(path, text);
      else if (doc.format === 'airtime-index') await loadIndex(nodeReader);
      else if (doc.format === 'airtime-scene') await loadSceneBundle(nodeReader, parseScene(path, text).id, index);
      else {
        // A palette is read against the character of each scene that uses it.
        const users = index.scenes.filter((s) => shipped(s.file).palette === path);
        expect(users.length, `${path}: no scene uses it`).toBeGreaterThan(0);
        for (const s of users) parsePalette(path, text, parseCharacter(shipped(s.file).character, readFileSync(MODELS_DIR + shipped(s.file).character, 'utf8')));
      }
    }
  });
});

type Edit = [string, (d: any) => void];

/** Each edit of a shipped file must be refused by the published schema and by the loader. */
function refusedByBoth(format: string, path: string, load: (file: string, text: string) => unknown, edits: Edit[]) {
  describe(`broken ${format} files`, () => {
    for (const [what, edit] of edits) {
      it(`refuses ${what}, as the loader does`, async () => {
        const doc = structuredClone(shipped(path));
        edit(doc);
        const validate = validators[SCHEMA_OF[doc.format] ?? SCHEMA_OF[`airtime-${format}`]];
        expect(validate(doc)).toBe(false);
        await expect((async () => load(path, JSON.stringify(doc)))()).rejects.toThrow(ModelError);
      });
    }
  });
}

refusedByBoth('motion', 'motions/dive-101b.json', parseMotion, [
  ['a wrong format', (d) => (d.format = 'airtime-scene')],
  ['a future version', (d) => (d.version = 2)],
  ['missing events', (d) => delete d.events],
  ['an unknown field', (d) => (d.tempo = 3)],
  ['an unknown event field', (d) => (d.events[0].force = [0, 1, 0])],
  ['x above 1', (d) => (d.events[1].x = 1.2)],
  ['a negative time', (d) => (d.events[0].t = -1)],
  ['a time as text', (d) => (d.events[2].t = '1.5')],
  ['a scene id with markup', (d) => (d.scene = '<img src=x>')],
  ['too many events', (d) => (d.events = Array.from({ length: 501 }, () => ({ t: 0, action: 'pike', x: 0, y: 0 })))],
  ['an event missing y', (d) => delete d.events[3].y],
]);

refusedByBoth('character', 'characters/skier.json', parseCharacter, [
  ['an unknown body field', (d) => (d.bodies[1].colour = '#ffffff')],
  ['a missing mass', (d) => delete d.bodies[0].mass],
  ['a zero inertia moment', (d) => (d.bodies[0].inertia[1] = 0)],
  ['an unknown shape', (d) => (d.bodies[0].shape = { type: 'cone', radius: 0.1 })],
  ['a sphere with a length', (d) => (d.bodies[0].shape = { type: 'sphere', radius: 0.1, length: 0.2 })],
  ['a hinge with two dofs', (d) => d.joints.find((j: any) => j.type === 'hinge').dofs.push({ name: 'x', axis: [0, 1, 0], range: [0, 1], kp: 1, kd: 1 })],
  ['a fixed joint with a torque limit', (d) => (d.joints.find((j: any) => j.type === 'fixed').torqueLimit = 10)],
  ['a servo joint without a torque limit', (d) => delete d.joints[0].torqueLimit],
  ['too many grips', (d) => (d.grips = Array.from({ length: 9 }, (_, i) => ({ ...d.grips[0], name: `g${i}` })))],
  ['a grip reach of 0', (d) => (d.grips[0].reach = 0)],
]);

refusedByBoth('scene', 'scenes/aerials-site.json', parseScene, [
  ['an unknown field', (d) => (d.gravity = -9.81)],
  ['an unknown static shape', (d) => (d.statics[0].shape = 'cylinder')],
  ['a profile with a box\'s field', (d) => (d.statics[0].normal = [0, 1, 0])],
  ['a profile segment that is neither straight nor arc', (d) => (d.statics[0].profile.segments[1] = { length: 3, to: 5 })],
  ['a colour that is not #rrggbb', (d) => (d.statics[0].color = 'white')],
  ['a friction that is text', (d) => (d.contactMaterials[1].friction = 'low')],
  ['a runEnd of an unknown kind', (d) => (d.runEnd.after = 'stopped')],
  ['no placements', (d) => (d.placements = {})],
  ['a fractional solver iteration count', (d) => (d.physics.solverIterations = 2.5)],
  ['a mesh with an index that is not a whole number', (d) => d.statics.push({ shape: 'mesh', vertices: [[0, 0, 0], [1, 0, 0], [0, 0, 1]], triangles: [[0, 1.5, 2]] })],
  ['a mesh without triangles', (d) => d.statics.push({ shape: 'mesh', vertices: [[0, 0, 0], [1, 0, 0], [0, 0, 1]], triangles: [] })],
  ['a mesh with too many vertices', (d) => d.statics.push({ shape: 'mesh', vertices: Array.from({ length: 4097 }, (_, i) => [i, 0, 0]), triangles: [[0, 1, 2]] })],
]);

refusedByBoth('palette', 'palettes/diving.json', (file, text) =>
  parsePalette(file, text, parseCharacter('characters/diver.json', readFileSync(MODELS_DIR + 'characters/diver.json', 'utf8'))), [
  ['an unknown action field', (d) => (d.actions[0].colour = 'red')],
  ['no actions', (d) => (d.actions = [])],
  ['13 columns', (d) => (d.columns = 13)],
  ['an unknown effect kind', (d) => (d.actions[0].x.effects[0].kind = 'teleport')],
  ['a dofs effect with a range', (d) => (d.actions[6].y.effects[0] = { kind: 'dofs', dofs: {}, range: [0, 1] })],
  ['a duration effect past 10 s', (d) => (d.actions[6].y.effects[0] = { kind: 'duration', range: [0, 11] })],
  ['a grip held with a number', (d) => (d.actions[0].grips = { hands: 1 })],
]);

refusedByBoth('index', 'index.json', (_file, text) => loadIndex(async () => text), [
  ['a scene without a file', (d) => delete d.scenes[0].file],
  ['a bench target of 0', (d) => (d.scenes[0].bench.realtimeTarget = 0)],
  ['an unknown motion field', (d) => (d.motions[0].dd = 1.4)],
]);

describe('the checker under the page\'s Content-Security-Policy', () => {
  it('never compiles code: TypeBox\'s compiler is not imported, and files load with Function and eval refused', async () => {
    const sources = readdirSync(new URL('../web/src/model/', import.meta.url), { recursive: true, encoding: 'utf8' }).filter((f) => f.endsWith('.ts'));
    for (const f of sources) expect(readFileSync(new URL(`../web/src/model/${f}`, import.meta.url), 'utf8'), f).not.toMatch(/typebox\/compiler|new Function|\beval\(/);
    const g = globalThis as { Function: FunctionConstructor; eval: typeof eval };
    const [F, E] = [g.Function, g.eval];
    const refuse = () => {
      throw new Error('refused: the page\'s CSP has no unsafe-eval');
    };
    g.Function = refuse as unknown as FunctionConstructor;
    g.eval = refuse as unknown as typeof eval;
    try {
      const index = await loadIndex(nodeReader);
      for (const s of index.scenes) await loadSceneBundle(nodeReader, s.id, index);
      for (const m of index.motions) parseMotion(m.file, await nodeReader(m.file));
      // And a broken file is explained without compiling anything either.
      expect(() => parseMotion('m.json', JSON.stringify({ ...shipped('motions/dive-101b.json'), tempo: 1 }))).toThrow('m.json: unknown field "tempo"');
    } finally {
      g.Function = F;
      g.eval = E;
    }
  });
});
