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
