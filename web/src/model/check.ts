// Reading untrusted JSON (model files, motion files, share links). The structure of every file
// format is one TypeBox schema (web/src/model/schema/), which is also its published JSON Schema
// (schemas/*.schema.json). A document is checked against it with TypeBox's interpreting checker
// (Value.Check and Value.Errors: no code generation, so it runs under the page's CSP without
// 'unsafe-eval'), and the first problem becomes a ModelError naming the file, the field path and
// what is wrong, e.g.
//   characters/example.json: joints[3].dofs[0].range: lo (40) is above hi (10)
// Rules a schema cannot state (lo <= hi, names that refer to other entries or other files) are
// checked by each format's parser after the schema, with the same kind of message.
import type { Static, TSchema } from '@sinclair/typebox';
import { Errors, ValueErrorType, type ValueError } from '@sinclair/typebox/errors';
import { Check } from '@sinclair/typebox/value';

export class ModelError extends Error {
  constructor(
    readonly file: string,
    readonly path: string,
    readonly problem: string,
  ) {
    super(`${file}: ${path ? path + ': ' : ''}${problem}`);
    this.name = 'ModelError';
  }
}

/** A field path as messages spell it: `joints[3].dofs[0].range`, `actions[6].pose.hip_l.flex`. */
export function fieldPath(...parts: (string | number)[]): string {
  let out = '';
  for (const p of parts) out += typeof p === 'number' ? `[${p}]` : out ? `.${p}` : p;
  return out;
}

/** A value as a message shows it: `the string "abc"`, `number 3`, `an object`. */
export function describeValue(v: unknown): string {
  if (v === null) return 'null';
  if (v === undefined) return 'nothing';
  if (Array.isArray(v)) return 'an array';
  if (typeof v === 'string') return `the string ${JSON.stringify(v.length > 40 ? v.slice(0, 40) + '...' : v)}`;
  return typeof v === 'object' ? 'an object' : `${typeof v} ${String(v)}`;
}

export function parseJson(file: string, text: string): unknown {
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new ModelError(file, '', `not valid JSON (${(e as Error).message})`);
  }
}

/** Checks a file's "format" and "version" before anything else: a wrong kind of file should say so. */
export function checkHeader(file: string, doc: unknown, format: string, version: number): void {
  if (typeof doc !== 'object' || doc === null || Array.isArray(doc)) throw new ModelError(file, '', `expected an object, got ${describeValue(doc)}`);
  const d = doc as Record<string, unknown>;
  if (!Object.hasOwn(d, 'format')) throw new ModelError(file, 'format', 'is missing');
  if (d.format !== format) throw new ModelError(file, 'format', `expected "${format}", got ${describeValue(d.format)}: is this the right kind of file?`);
  if (!Object.hasOwn(d, 'version')) throw new ModelError(file, 'version', 'is missing');
  const v = d.version;
  if (typeof v !== 'number' || !Number.isInteger(v)) throw new ModelError(file, 'version', `expected a whole number, got ${describeValue(v)}`);
  if (v !== version) throw new ModelError(file, 'version', `version ${v} is not supported (this build reads version ${version})`);
}

/** The document, typed by its schema; a ModelError naming the first problem when it does not fit. */
export function validate<T extends TSchema>(file: string, schema: T, doc: unknown): Static<T> {
  if (Check(schema, doc)) return doc as Static<T>;
  const { path, problem } = explain(schema, doc, []);
  throw new ModelError(file, fieldPath(...path), problem);
}

/** JSON text to a checked document of one format: JSON, then the header, then the schema. */
export function readDocument<T extends TSchema>(file: string, text: string, schema: T, format: string, version: number): Static<T> {
  const doc = parseJson(file, text);
  checkHeader(file, doc, format, version);
  return validate(file, schema, doc);
}

// ---------------------------------------------------------------------------------------------
// From TypeBox's errors to one message. The schemas may carry `errorMessage` (the keyword of
// ajv-errors): the rule to report when that node fails, followed by what was found (a count for
// arrays and objects).

type Path = (string | number)[];
type Node = TSchema & Record<string, any>;

/** Errors looked at before settling on the first: a file can be wrong in thousands of places. */
const MAX_ERRORS = 256;

function explain(schema: TSchema, value: unknown, at: Path): { path: Path; problem: string } {
  let first: ValueError | undefined;
  let unknown: ValueError | undefined;
  let n = 0;
  for (const e of Errors(schema, value)) {
    first ??= e;
    // A misspelt field explains the "missing" one beside it, so unknown fields are told first.
    if (e.type === ValueErrorType.ObjectAdditionalProperties) {
      unknown = e;
      break;
    }
    if (++n >= MAX_ERRORS) break;
  }
  const e = unknown ?? first;
  if (!e) return { path: at, problem: 'does not fit the format' };
  const path = [...at, ...pointerPath(value, e.path)];
  if (e.type === ValueErrorType.Union) return explainUnion(e.schema as Node, e.value, path);
  if (e.type === ValueErrorType.ObjectAdditionalProperties) {
    const key = path.pop() as string;
    const known = Object.keys((e.schema as Node).properties ?? {});
    const near = known.find((a) => a.toLowerCase() === key.toLowerCase() || editDistance(a, key) <= 2);
    return { path, problem: `unknown field "${key}"${near ? ` (did you mean "${near}"?)` : ''}` };
  }
  return { path, problem: problem(e.type, e.schema as Node, e.value) };
}

/** A JSON pointer into `root` as path parts: array indices as numbers, object keys as strings. */
function pointerPath(root: unknown, pointer: string): Path {
  const out: Path = [];
  let v = root as any;
  for (const raw of pointer.split('/').slice(1)) {
    const key = raw.replace(/~1/g, '/').replace(/~0/g, '~');
    if (Array.isArray(v) && /^\d+$/.test(key)) {
      out.push(Number(key));
      v = v[Number(key)];
    } else {
      out.push(key);
      v = v !== null && typeof v === 'object' ? v[key] : undefined;
    }
  }
  return out;
}

const jsonType = (v: unknown): string =>
  v === null ? 'null' : Array.isArray(v) ? 'array' : typeof v === 'number' ? 'number' : typeof v;
const typeName: Record<string, string> = { number: 'a number', integer: 'a whole number', string: 'a string', object: 'an object', array: 'an array', boolean: 'true or false' };
const quoted = (vs: unknown[]) => vs.map((c) => JSON.stringify(c)).join(', ');

/** A value that fits none of a union's variants: the variant it was meant to be, and why not. */
function explainUnion(schema: Node, value: unknown, path: Path): { path: Path; problem: string } {
  const variants = schema.anyOf as Node[];
  if (variants.every((s) => 'const' in s)) {
    const choices = variants.map((s) => s.const);
    if (typeof value === 'string' && choices.every((c) => typeof c === 'string')) return { path, problem: `"${value}" is not one of ${quoted(choices)}` };
    return { path, problem: `expected one of ${quoted(choices)}, got ${describeValue(value)}` };
  }
  const t = jsonType(value);
  const candidates = variants.filter((s) => s.type === t || (s.type === 'integer' && t === 'number'));
  if (candidates.length === 0) {
    const types = [...new Set(variants.map((s) => typeName[s.type] ?? 'something else'))];
    return { path, problem: `expected ${types.join(' or ')}, got ${describeValue(value)}` };
  }
  if (candidates.length === 1) return explain(candidates[0], value, path);
  const obj = value as Record<string, unknown>;
  // A discriminated union (a "shape", "kind" or "type" field): that field says which variant.
  const tag = Object.keys(candidates[0].properties ?? {}).find((k) => candidates.every((s) => s.properties?.[k] && 'const' in s.properties[k]));
  if (tag) {
    if (!Object.hasOwn(obj, tag)) return { path: [...path, tag], problem: 'is missing' };
    const chosen = candidates.find((s) => s.properties[tag].const === obj[tag]);
    if (chosen) return explain(chosen, value, path);
    return explainUnion({ anyOf: candidates.map((s) => s.properties[tag]) } as unknown as Node, obj[tag], [...path, tag]);
  }
  // Otherwise the variant whose fields the value uses most (a straight {length, slope} or an arc {radius, to}).
  const score = (s: Node) => Object.keys(obj ?? {}).filter((k) => s.properties && k in s.properties).length;
  const best = candidates.reduce((a, b) => (score(b) > score(a) ? b : a));
  return explain(best, value, path);
}

function problem(type: ValueErrorType, s: Node, v: unknown): string {
  const T = ValueErrorType;
  // A value of the wrong kind is told as such; a schema's own message is for the rules of its kind.
  const wrongKind = [T.Object, T.Array, T.Number, T.Integer, T.String, T.Boolean].includes(type);
  if (typeof s.errorMessage === 'string' && !wrongKind) {
    const got = Array.isArray(v) ? v.length : v !== null && typeof v === 'object' ? Object.keys(v).length : describeValue(v);
    return `${s.errorMessage}, got ${got}`;
  }
  const range = () => `${v} is outside [${s.minimum ?? -Infinity}, ${s.maximum ?? Infinity}]`;
  switch (type) {
    case T.ObjectRequiredProperty: return 'is missing';
    case T.Object: return `expected an object, got ${describeValue(v)}`;
    case T.ObjectMinProperties: return `needs at least ${s.minProperties} entr${s.minProperties === 1 ? 'y' : 'ies'}`;
    case T.ObjectMaxProperties: return `at most ${s.maxProperties} entries, got ${Object.keys(v as object).length}`;
    case T.Array: return `expected an array, got ${describeValue(v)}`;
    case T.ArrayMinItems: return `expected at least ${s.minItems} entries, got ${(v as unknown[]).length}`;
    case T.ArrayMaxItems: return `expected at most ${s.maxItems} entries, got ${(v as unknown[]).length}`;
    case T.Number: return `expected a finite number, got ${describeValue(v)}`;
    case T.Integer: return typeof v === 'number' && Number.isFinite(v) ? `expected a whole number, got ${v}` : `expected a whole number, got ${describeValue(v)}`;
    case T.NumberMinimum: case T.NumberMaximum: case T.IntegerMinimum: case T.IntegerMaximum: return range();
    case T.NumberExclusiveMinimum: case T.IntegerExclusiveMinimum:
      return s.exclusiveMinimum === 0 ? `must be positive, got ${v}` : `must be above ${s.exclusiveMinimum}, got ${v}`;
    case T.NumberExclusiveMaximum: case T.IntegerExclusiveMaximum: return `must be below ${s.exclusiveMaximum}, got ${v}`;
    case T.String: return `expected a string, got ${describeValue(v)}`;
    case T.StringMaxLength: return `longer than ${s.maxLength} characters`;
    case T.StringMinLength: return `shorter than ${s.minLength} characters`;
    case T.StringPattern: return `${describeValue(v)} does not match ${s.pattern}`;
    case T.Boolean: return `expected true or false, got ${describeValue(v)}`;
    case T.Literal: return `expected ${JSON.stringify(s.const)}, got ${describeValue(v)}`;
    case T.Never: return 'is not allowed here';
    default: return `does not fit the format (${ValueErrorType[type]})`;
  }
}

function editDistance(a: string, b: string): number {
  const d = Array.from({ length: a.length + 1 }, (_, i) => [i, ...Array(b.length).fill(0)] as number[]);
  for (let j = 1; j <= b.length; j++) d[0][j] = j;
  for (let i = 1; i <= a.length; i++)
    for (let j = 1; j <= b.length; j++)
      d[i][j] = Math.min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1));
  return d[a.length][b.length];
}
