// The Vitest suites the mutation run (scripts/mutation.sh) uses against the code it mutates: the
// judge, the model readers, the link codec and the optimizer; the whole-preset suites are left out
// to keep a run within the hour on two cores.
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    root: '.',
    include: [
      'tests/judge.test.ts', 'tests/models.test.ts', 'tests/schema.test.ts', 'tests/link.test.ts',
      'tests/offline.test.ts', 'tests/takeEdits.test.ts',
    ],
    testTimeout: 60_000,
  },
});
