#!/usr/bin/env bash
# Configures (once) and builds monocle in Release into build/.
#   tools/build.sh            everything: host, agents, tests, benchmarks
#   tools/build.sh host       only what a run needs: host, scenegen, shipped agents
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -f build/build.ninja ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build build -j "$(nproc)" ${1:+--target "$1"}
