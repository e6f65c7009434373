// Writes the JSON Schema of every file format into schemas/ from its one source, the TypeBox
// schemas in web/src/model/schema/ (the same objects the loader checks files with).
//   npm run schemas            write schemas/*.schema.json
//   npm run schemas -- --check exit 1 if a committed file differs from what would be written
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { PUBLISHED, schemaText } from '../web/src/model/schema/publish';

const dir = fileURLToPath(new URL('../schemas/', import.meta.url));
const check = process.argv.includes('--check');
let stale = 0;
for (const name of Object.keys(PUBLISHED)) {
  const text = schemaText(name);
  let old: string | undefined;
  try {
    old = readFileSync(dir + name, 'utf8');
  } catch {
    old = undefined;
  }
  if (old === text) continue;
  if (check) {
    console.error(`schemas/${name} is out of date: run npm run schemas`);
    stale++;
  } else {
    writeFileSync(dir + name, text);
    console.log(`wrote schemas/${name}`);
  }
}
process.exit(stale ? 1 : 0);
