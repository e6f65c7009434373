// Reading untrusted JSON (model files, motion files, share links) field by field. Every failure
// throws a ModelError naming the file, the field path and what is wrong, e.g.
//   characters/example.json: joints[3].dofs[0].range: lo (40) is above hi (10)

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

/** A cursor on one value inside a file, knowing its path for error messages. */
export class Field {
  constructor(
    readonly file: string,
    readonly path: string,
    readonly value: unknown,
  ) {}

  fail(problem: string): never {
    throw new ModelError(this.file, this.path, problem);
  }

  private child(key: string | number, value: unknown): Field {
    const path = typeof key === 'number' ? `${this.path}[${key}]` : this.path ? `${this.path}.${key}` : key;
    return new Field(this.file, path, value);
  }

  private describe(): string {
    const v = this.value;
    if (v === null) return 'null';
    if (Array.isArray(v)) return 'an array';
    if (typeof v === 'string') return `the string ${JSON.stringify(v.length > 40 ? v.slice(0, 40) + '...' : v)}`;
    return typeof v === 'object' ? 'an object' : `${typeof v} ${String(v)}`;
  }

  object(allowed?: readonly string[]): Field {
    const v = this.value;
    if (typeof v !== 'object' || v === null || Array.isArray(v)) this.fail(`expected an object, got ${this.describe()}`);
    if (allowed) {
      for (const key of Object.keys(v as object)) {
        if (!allowed.includes(key)) {
          const near = allowed.find((a) => a.toLowerCase() === key.toLowerCase() || editDistance(a, key) <= 2);
          this.fail(`unknown field "${key}"${near ? ` (did you mean "${near}"?)` : ''}`);
        }
      }
    }
    return this;
  }

  has(key: string): boolean {
    return typeof this.value === 'object' && this.value !== null && Object.hasOwn(this.value, key);
  }

  get(key: string): Field {
    this.object();
    const record = this.value as Record<string, unknown>;
    if (!Object.hasOwn(record, key)) this.child(key, undefined).fail('is missing');
    return this.child(key, record[key]);
  }

  opt(key: string): Field | undefined {
    return this.has(key) ? this.get(key) : undefined;
  }

  keys(): string[] {
    return Object.keys(this.object().value as object);
  }

  array(minLength = 0, maxLength = Infinity): Field[] {
    const v = this.value;
    if (!Array.isArray(v)) this.fail(`expected an array, got ${this.describe()}`);
    if (v.length < minLength) this.fail(`expected at least ${minLength} entries, got ${v.length}`);
    if (v.length > maxLength) this.fail(`expected at most ${maxLength} entries, got ${v.length}`);
    return v.map((item, i) => this.child(i, item));
  }

  number(min = -Infinity, max = Infinity): number {
    const v = this.value;
    if (typeof v !== 'number' || !Number.isFinite(v)) this.fail(`expected a finite number, got ${this.describe()}`);
    if (v < min || v > max) this.fail(`${v} is outside [${min}, ${max}]`);
    return v;
  }

  isNumber(): boolean {
    return typeof this.value === 'number';
  }

  integer(min = -Infinity, max = Infinity): number {
    const v = this.number(min, max);
    if (!Number.isInteger(v)) this.fail(`expected a whole number, got ${v}`);
    return v;
  }

  positive(): number {
    const v = this.number();
    if (!(v > 0)) this.fail(`must be positive, got ${v}`);
    return v;
  }

  string(maxLength = 200): string {
    const v = this.value;
    if (typeof v !== 'string') this.fail(`expected a string, got ${this.describe()}`);
    if (v.length > maxLength) this.fail(`longer than ${maxLength} characters`);
    return v;
  }

  oneOf<T extends string>(choices: readonly T[]): T {
    const v = this.string();
    if (!choices.includes(v as T)) this.fail(`"${v}" is not one of ${choices.map((c) => `"${c}"`).join(', ')}`);
    return v as T;
  }

  boolean(): boolean {
    if (typeof this.value !== 'boolean') this.fail(`expected true or false, got ${this.describe()}`);
    return this.value;
  }

  vec(n: number): number[] {
    return this.array(n, n).map((f) => f.number());
  }

  /** [lo, hi] with lo <= hi. */
  range(): [number, number] {
    const [lo, hi] = this.vec(2);
    if (lo > hi) this.fail(`lo (${lo}) is above hi (${hi})`);
    return [lo, hi];
  }

  /** Checks the file's "format" and "version" header. */
  header(format: string, version: number): void {
    const f = this.get('format');
    if (f.value !== format) f.fail(`expected "${format}", got ${f.describe()}: is this the right kind of file?`);
    const v = this.get('version').integer();
    if (v !== version) this.get('version').fail(`version ${v} is not supported (this build reads version ${version})`);
  }
}

export function parseJson(file: string, text: string): Field {
  try {
    return new Field(file, '', JSON.parse(text));
  } catch (e) {
    throw new ModelError(file, '', `not valid JSON (${(e as Error).message})`);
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
