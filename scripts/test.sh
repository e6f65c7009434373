#!/usr/bin/env bash
# Sets up everything (with Chromium) and runs every test: type check, Vitest (TypeScript and the
# real .wasm in Node, no browser), Playwright (headless Chromium against the production build).
# Ends with a line per runner and one line "N passed, N failed".
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
bash scripts/setup.sh --browser || exit 1
source scripts/env.sh

out="$(mktemp -d)"
status=0
echo "== type check"
npx tsc --noEmit -p tsconfig.json || status=1
echo "== vitest"
npx vitest run --reporter=default --reporter=json --outputFile="$out/vitest.json" || status=1
echo "== playwright"
PLAYWRIGHT_JSON_OUTPUT_NAME="$out/playwright.json" npx playwright test --reporter=list,json || status=1

node - "$out" <<'JS'
const fs = require('fs');
const dir = process.argv[2];
let passed = 0, failed = 0;
try {
  const v = JSON.parse(fs.readFileSync(dir + '/vitest.json', 'utf8'));
  console.log(`vitest (Node, real wasm, no browser): ${v.numPassedTests} passed, ${v.numFailedTests} failed`);
  passed += v.numPassedTests; failed += v.numFailedTests;
} catch { failed += 1; console.log('vitest: no report'); }
try {
  const p = JSON.parse(fs.readFileSync(dir + '/playwright.json', 'utf8'));
  const bad = p.stats.unexpected + (p.stats.flaky || 0);
  console.log(`playwright (headless Chromium, built site): ${p.stats.expected} passed, ${bad} failed`);
  passed += p.stats.expected; failed += bad;
} catch { failed += 1; console.log('playwright: no report'); }
console.log(`${passed} passed, ${failed} failed`);
JS
exit $status
