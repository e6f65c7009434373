#!/usr/bin/env bash
# Builds the simulation core for WebAssembly into web/src/sim/generated/ (ES module + .wasm).
#   bash wasm/build.sh           wasm build (needs emcmake: Debian's emscripten package)
#   bash wasm/build.sh native    native build with g++ into wasm/build/native (debugging, profiling)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
jobs="$(nproc 2>/dev/null || echo 2)"

bash "$here/fetch-ode.sh"

# Emscripten has no __linux__, so ODE's generated config.h stops at "Need some help identifying the
# platform". Teach ODE's template that Emscripten is a Linux-like platform (one line, idempotent).
cfg="$here/third_party/ode-0.16.2/config.h.cmake.in"
if ! grep -q '__EMSCRIPTEN__' "$cfg"; then
  sed -i 's/^#elif defined(__linux__)$/#elif defined(__linux__) || defined(__EMSCRIPTEN__)/' "$cfg"
fi

# ODE's height-field collider allocates in the step, which the core must not (two patches, the
# contacts the same bit for bit, idempotent):
# - each call that tests the triangles' vertices builds a temporary ray geom on the stack, and a
#   geom's constructor allocates its position record: one ray, made once, is reused instead (its
#   length, position and direction are set before each use; the build has no threads);
# - its scratch grid is reallocated whenever a zone is wider or deeper than the last, at the new
#   zone's size, so zones of other shapes reallocate it back and forth: it now only grows;
# - each plane's triangle list is reserved for the triangles left in the zone, so every slot grows
#   again and again: each is reserved for the whole plane buffer, which only grows.
hf="$here/third_party/ode-0.16.2/ode/src/heightfield.cpp"
if grep -q '^        dxRay tempRay(0, 1); $' "$hf"; then
  sed -i 's|^        dxRay tempRay(0, 1); $|        static dxRay tempRay(0, 1); // Airtime: made once, not a malloc per collision|' "$hf"
fi
if grep -q '^            allocateHeightBuffer(numX, numZ);$' "$hf"; then
  sed -i 's|^            allocateHeightBuffer(numX, numZ);$|            allocateHeightBuffer(dMAX((sizeint)numX, tempHeightBufferSizeX), dMAX((sizeint)numZ, tempHeightBufferSizeZ)); // Airtime: grows only|' "$hf"
fi
if grep -q '^            currPlane->resetTriangleListSize(numTri - k);$' "$hf"; then
  sed -i 's|^            currPlane->resetTriangleListSize(numTri - k);$|            currPlane->resetTriangleListSize(tempPlaneBufferSize); // Airtime: reserved once per buffer size|' "$hf"
fi

# The SOR solver's row update, the step's hot loop, in pairs of doubles: the same operations in the
# same order, so the same bits as ODE's scalar loop, in about two thirds of the instructions
# (patches/ode-quickstep-row-pairs.patch; idempotent).
qs="$here/third_party/ode-0.16.2/ode/src/quickstep.cpp"
if ! grep -q 'airtime_row_dot' "$qs"; then
  command -v patch >/dev/null || { echo "build.sh: patch not found (apt-get install patch)" >&2; exit 1; }
  patch -s -p1 -N -d "$here/third_party/ode-0.16.2" < "$here/patches/ode-quickstep-row-pairs.patch"
fi

if [ "${1:-wasm}" = "native" ]; then
  cmake -S "$here" -B "$here/build/native" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$here/build/native" -j "$jobs" --target airtime_native_check airtime_replay
  echo "native build: $here/build/native/{airtime_native_check,airtime_replay}"
  exit 0
fi

command -v emcmake >/dev/null || { echo "build.sh: emcmake not found (apt-get install emscripten)" >&2; exit 1; }
# Debian's emcc runs its JS optimizer with the system node, which finds Debian's acorn only here.
export NODE_PATH=/usr/share/nodejs
# The Emscripten toolchain calls the processor "x86", which makes ODE compile x86 rdtsc assembly.
emcmake cmake -S "$here" -B "$here/build/wasm" -DCMAKE_BUILD_TYPE=Release \
  -DEMSCRIPTEN_SYSTEM_PROCESSOR=wasm32 >/dev/null
cmake --build "$here/build/wasm" -j "$jobs" --target airtime_sim
out="$root/web/src/sim/generated"
mkdir -p "$out"
cp "$here/build/wasm/airtime_sim.mjs" "$here/build/wasm/airtime_sim.wasm" "$out/"
echo "wasm build: $out/airtime_sim.{mjs,wasm} ($(stat -c %s "$out/airtime_sim.wasm") bytes)"
