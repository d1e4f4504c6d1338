#!/usr/bin/env bash
# Runs each libFuzzer harness of a fuzz build for a bounded time:
#   tools/fuzz.sh [BUILD_DIR [SECONDS [HARNESS...]]]     (build-fuzz, 60, all)
# Each harness starts from its seed corpus (tests/fuzz/corpus/<name>, read
# only) and keeps what it finds in BUILD_DIR/fuzz-corpus/<name>, so a longer
# local run carries on where the last one stopped. A crash, leak, timeout or
# sanitizer report stops that harness and fails the script; the input is
# saved as BUILD_DIR/fuzz-artifacts/<name>-crash-<sha1> (add it to the seed
# corpus with the fix: docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build-fuzz}"
seconds="${2:-60}"
shift $(($# < 2 ? $# : 2))
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  for corpus in tests/fuzz/corpus/*/; do harnesses+=("$(basename "$corpus")"); done
fi

# 2 GiB: a labels file may ask for up to 10 million frames (about 400 MB),
# which is allowed; more than that is a finding. 10 s for one input is a hang.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
failed=()
for name in "${harnesses[@]}"; do
  mkdir -p "$build/fuzz-corpus/$name" "$build/fuzz-artifacts"
  dict=()
  if [ -f "tests/fuzz/$name.dict" ]; then dict=(-dict="tests/fuzz/$name.dict"); fi
  echo "fuzz: $name for ${seconds} s"
  start=$(date +%s)
  if ! "$build/bin/fuzz_$name" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -max_len=16384 -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$name-" \
    "${dict[@]}" "$build/fuzz-corpus/$name" "tests/fuzz/corpus/$name" \
    >"$build/fuzz-artifacts/$name.log" 2>&1; then
    failed+=("$name")
    tail -n 60 "$build/fuzz-artifacts/$name.log"
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$build/fuzz-artifacts/$name.log" |
    sed "s/^/fuzz: $name /" || true
  echo "fuzz: $name done in $(($(date +%s) - start)) s"
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]} (inputs in $build/fuzz-artifacts/)" >&2
  exit 1
fi
