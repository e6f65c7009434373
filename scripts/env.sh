# Sourced by the scripts: puts the project's private Node (made by setup.sh when the machine has no
# Node new enough for Vite 8, which needs 20.19+ or 22.12+) ahead on PATH.
airtime_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ -x "$airtime_root/.tools/node/bin/node" ]; then
  export PATH="$airtime_root/.tools/node/bin:$PATH"
fi
