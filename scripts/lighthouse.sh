#!/usr/bin/env bash
# Lighthouse on the built site (mobile, its default simulated throttling), outside CI: builds,
# serves with `vite preview` and prints the four category scores and the main metrics. Fetches
# Lighthouse 12.8 from npm on first use; uses Debian's Chromium with software WebGL.
#   bash scripts/lighthouse.sh [out.json]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-/tmp/airtime-lighthouse.json}"
npx vite build >/dev/null
npx vite preview --port 4174 --strictPort >/dev/null 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
for _ in $(seq 50); do curl -sf -o /dev/null http://127.0.0.1:4174/ && break; sleep 0.2; done
CHROME_PATH="${CHROME_PATH:-/usr/bin/chromium}" npx -y lighthouse@12.8.2 http://127.0.0.1:4174/ --quiet \
  --chrome-flags="--headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader" \
  --output=json --output-path="$out"
node -e '
const r = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
for (const [k, v] of Object.entries(r.categories)) console.log(k.padEnd(16), Math.round(v.score * 100));
for (const k of ["cumulative-layout-shift", "total-blocking-time", "interactive", "largest-contentful-paint"]) console.log(k.padEnd(26), r.audits[k].displayValue);
' "$out"
