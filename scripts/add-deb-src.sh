#!/usr/bin/env bash
# Adds a deb-src stanza (same URIs, suites and key as the system's Debian list) so `apt-get source` works.
set -euo pipefail
out=/etc/apt/sources.list.d/airtime-deb-src.sources
[ -f "$out" ] && exit 0
if [ -f /etc/apt/sources.list.d/debian.sources ]; then
  sed -e 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources | grep -v '^#' > "$out"
elif [ -f /etc/apt/sources.list.d/ubuntu.sources ]; then
  sed -e 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/ubuntu.sources | grep -v '^#' > "$out"
elif [ -f /etc/apt/sources.list ]; then
  grep -E '^deb ' /etc/apt/sources.list | sed 's/^deb /deb-src /' > /etc/apt/sources.list.d/airtime-deb-src.list
else
  echo "add-deb-src: no apt source list found" >&2; exit 1
fi
apt-get update -q >/dev/null
