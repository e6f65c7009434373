#!/usr/bin/env bash
# Mutation testing (Stryker with its Vitest runner) over the judge, the model readers, the link
# codec and the timing optimizer: each mutant must make a test fail. Not part of CI (it takes the
# better part of an hour); the report lands in reports/mutation/ (mutation.html, mutation.json).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
source scripts/env.sh
npx stryker run stryker.config.json
