#!/usr/bin/env bash
# Sets up everything, builds the static site into dist/ and serves it; prints the URL.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
source scripts/env.sh
npx vite build --logLevel warn
echo
echo "Airtime is at http://127.0.0.1:4173/  (Ctrl-C stops the server)"
exec npx vite preview --host 127.0.0.1 --port 4173 --strictPort
