#!/usr/bin/env bash
# The whole test suite: builds what is needed, then runs every test with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 600
