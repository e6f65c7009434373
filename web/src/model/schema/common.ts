// Building blocks of the file-format schemas. Every schema here is plain JSON Schema (TypeBox's
// types are JSON Schema objects), so the same object checks files at run time, gives the
// TypeScript types (Static<>) and is written out as schemas/*.schema.json by scripts/schemas.ts.
// Conventions: objects refuse unknown fields; vectors are fixed-length arrays (JSON Schema 2020-12
// has no draft-07 tuple `items`, so their TypeScript tuple type is declared beside the schema);
// `errorMessage` (ajv-errors' keyword) is the rule a message reports when that node fails.
import { Type, type ArrayOptions, type ObjectOptions, type StringOptions, type TProperties, type TSchema, type TUnsafe } from '@sinclair/typebox';

export type Vec2 = [number, number];
export type Vec3 = [number, number, number];

/** An object that refuses fields it does not name. */
export const Strict = <T extends TProperties>(properties: T, options: ObjectOptions = {}) =>
  Type.Object(properties, { additionalProperties: false, ...options });

/** A number in [minimum, maximum]. */
export const Range = (minimum: number, maximum: number, description?: string) => Type.Number({ minimum, maximum, ...(description ? { description } : {}) });
export const Positive = (description?: string) => Type.Number({ exclusiveMinimum: 0, ...(description ? { description } : {}) });
export const Text = (maxLength = 200, options: StringOptions = {}) => Type.String({ maxLength, ...options });

/** A fixed-length array of `item`, typed as the tuple T. */
export function vector<T extends unknown[]>(n: number, item: TSchema = Type.Number(), options: ArrayOptions = {}): TUnsafe<T> {
  return Type.Array(item, { minItems: n, maxItems: n, ...options }) as unknown as TUnsafe<T>;
}
export const Vector2 = (options: ArrayOptions = {}, item?: TSchema) => vector<Vec2>(2, item, options);
export const Vector3 = (options: ArrayOptions = {}, item?: TSchema) => vector<Vec3>(3, item, options);
/** A pair of names. */
export const NamePair = (options: ArrayOptions = {}) => vector<[string, string]>(2, Type.String({ maxLength: 200 }), options);

export const Color = (description: string) =>
  Type.String({ pattern: '^#[0-9a-fA-F]{6}$', description, errorMessage: 'expected a colour like "#3a7bd5"' });

/** The two fields every file starts with. */
export const header = <F extends string>(format: F, version: 1) => ({
  format: Type.Literal(format, { description: 'Identifies the kind of file.' }),
  version: Type.Literal(version, { description: `Format version; this build reads version ${version} (a whole number).` }),
});

export const Description = Type.Optional(Type.String({ description: 'Free text for people reading the file (ignored by the simulator).' }));
