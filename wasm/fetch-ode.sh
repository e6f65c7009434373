#!/usr/bin/env bash
# Fetches ODE 0.16.2's release tarball from Debian's source package, checks its sha256 and unpacks it
# into wasm/third_party/ode-0.16.2 (ignored by git). Idempotent: does nothing when the tree is there.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
dest="$here/third_party"
tarball="ode_0.16.2.orig.tar.gz"
sha256="b26aebdcb015e2d89720ef48e0cb2e8a3ca77915f89d853893e7cc861f810f22"

if [ -f "$dest/ode-0.16.2/CMakeLists.txt" ]; then exit 0; fi
mkdir -p "$dest/download"
cd "$dest/download"

if [ ! -f "$tarball" ]; then
  if ! command -v apt-get >/dev/null; then
    echo "fetch-ode: need apt-get (Debian/Ubuntu), or put $tarball (upstream ODE 0.16.2) in $dest/download" >&2
    exit 1
  fi
  # apt-get source needs a deb-src entry; add one mirroring the system's own Debian source list.
  if ! apt-get source --download-only --print-uris ode >/dev/null 2>&1 || \
     [ -z "$(apt-get source --download-only --print-uris ode 2>/dev/null | grep orig.tar)" ]; then
    bash "$here/../scripts/add-deb-src.sh"
  fi
  apt-get source --download-only ode >/dev/null 2>&1 || apt-get source --download-only ode
fi
echo "$sha256  $tarball" | sha256sum -c --quiet - || { echo "fetch-ode: checksum mismatch for $tarball" >&2; exit 1; }
tar -xzf "$tarball" -C "$dest"
echo "fetch-ode: unpacked ODE 0.16.2 into $dest/ode-0.16.2"
