#!/usr/bin/env bash
# The whole test suite: builds what is needed, then runs every test with CTest.
#   tools/run-tests.sh              the suite on the Release build in build/
#   tools/run-tests.sh --asan       the suite under AddressSanitizer and
#                                   UndefinedBehaviorSanitizer in build-asan/
#                                   (the packaging tests left out)
#   tools/run-tests.sh --tsan       the threaded tests (schedulers, message space,
#                                   isolation) under ThreadSanitizer in build-tsan/
#   tools/run-tests.sh --fuzz [--fuzz-seconds N]
#                                   the libFuzzer harnesses (clang) in build-fuzz/:
#                                   each over its seed corpus, then N s each (60)
#   tools/run-tests.sh --sanitize   --asan, --tsan and --fuzz in turn
# docs/reliability.md ("Sanitizers and fuzzing") says what each covers.
set -euo pipefail
cd "$(dirname "$0")/.."

modes=()
fuzz_seconds=60
while [ $# -gt 0 ]; do
  case "$1" in
    --asan | --tsan | --fuzz) modes+=("${1#--}") ;;
    --sanitize) modes+=(asan tsan fuzz) ;;
    --fuzz-seconds)
      fuzz_seconds="${2:?--fuzz-seconds needs a number}"
      shift
      ;;
    *)
      echo "run-tests: unknown option '$1' (--asan, --tsan, --fuzz, --sanitize, --fuzz-seconds N)" >&2
      exit 2
      ;;
  esac
  shift
done

if [ ${#modes[@]} -eq 0 ]; then
  tools/build.sh
  ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 600
  exit 0
fi

# Debian's ccache, when installed, makes a second sanitized build cheap; a
# clean clone's first build is cold either way.
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

# -O1 with line tables: stacks with file:line at a fraction of -O2's compile
# time; assertions stay on (no NDEBUG).
configure() {
  local dir="$1"
  shift
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS_DEBUG="-O1 -g1" \
      -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DMONOCLE_BUILD_BENCH=OFF "${launcher[@]}" "$@"
  fi
}

run_asan() {
  configure build-asan -DMONOCLE_SANITIZE=address,undefined
  cmake --build build-asan -j "$(nproc)"
  ctest --test-dir build-asan --output-on-failure -j "$(nproc)" --timeout 900 --no-tests=error -LE packaging
}

run_tsan() {
  configure build-tsan -DMONOCLE_SANITIZE=thread
  cmake --build build-tsan -j "$(nproc)" --target monocle_threaded_tests
  ctest --test-dir build-tsan --output-on-failure -j "$(nproc)" --timeout 900 --no-tests=error -L threads
}

run_fuzz() {
  configure build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DMONOCLE_FUZZ=ON \
    -DMONOCLE_BUILD_TESTS=OFF
  cmake --build build-fuzz -j "$(nproc)" --target fuzzers
  # Each harness once over its seed corpus: the crashes found so far stay fixed.
  ctest --test-dir build-fuzz --output-on-failure -j "$(nproc)" --timeout 300 --no-tests=error
  tools/fuzz.sh build-fuzz "$fuzz_seconds"
}

for mode in "${modes[@]}"; do
  "run_$mode"
done
