// The published JSON Schemas (schemas/*.schema.json): the very schema objects the loader checks
// files with, written out with a $schema and an $id. scripts/schemas.ts writes them; a test holds
// the committed files to what this gives.
import type { TSchema } from '@sinclair/typebox';
import { CharacterFile } from './character';
import { IndexFile } from './modelIndex';
import { MotionFile } from './motion';
import { PaletteFile } from './palette';
import { SceneFile } from './scene';

/** File name under schemas/ to the schema of that format. */
export const PUBLISHED: Record<string, TSchema> = {
  'character.schema.json': CharacterFile,
  'scene.schema.json': SceneFile,
  'palette.schema.json': PaletteFile,
  'motion.schema.json': MotionFile,
  'index.schema.json': IndexFile,
};

export const SCHEMA_BASE = 'https://airtime.local/schemas/';

/** The text of one published schema: JSON Schema 2020-12, two-space indented, ending in a newline. */
export function schemaText(name: string): string {
  const { title, description, ...rest } = PUBLISHED[name] as TSchema & { title?: string; description?: string };
  // JSON drops TypeBox's symbol-keyed bookkeeping; what is left is the schema itself.
  const doc = { $schema: 'https://json-schema.org/draft/2020-12/schema', $id: SCHEMA_BASE + name, title, description, ...rest };
  return JSON.stringify(ordered(doc), null, 2) + '\n';
}

const FIRST = ['$schema', '$id', 'title', 'description', 'type', 'const'];

/** A copy with each node's keys in reading order: what it is first, then its constraints. */
function ordered(v: unknown): unknown {
  if (Array.isArray(v)) return v.map((x) => ordered(x));
  if (v === null || typeof v !== 'object') return v;
  const o = v as Record<string, unknown>;
  const keys = Object.keys(o);
  const sorted = [...FIRST.filter((k) => keys.includes(k)), ...keys.filter((k) => !FIRST.includes(k))];
  // The keys of `properties` and `patternProperties` are field names, kept in the file's order.
  const fields = (m: Record<string, unknown>) => Object.fromEntries(Object.entries(m).map(([k, x]) => [k, ordered(x)]));
  return Object.fromEntries(sorted.map((k) => [k, k === 'properties' || k === 'patternProperties' ? fields(o[k] as Record<string, unknown>) : ordered(o[k])]));
}
