#!/usr/bin/env bash
# The progress line of `monocle run`: shown when stderr is a terminal (here a
# pseudo-terminal made by util-linux `script`), ending on the final frame
# count; absent when stderr is a file, and with --quiet.
#   progress_on_terminal.sh <source dir> <monocle binary> <plugin folder>
set -euo pipefail
source_dir=$1 host=$2 plugins=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
command -v script >/dev/null || {
  echo "FAIL: util-linux 'script' is needed (Debian: bsdutils, see tools/install-deps.sh)"
  exit 1
}

run=("$host" run --config "$source_dir/config/ontology.yaml"
  --source "$source_dir/tests/data/sample/video.avi" --imu "$source_dir/tests/data/sample/imu.csv"
  --plugin-path "$plugins")
quoted=$(printf '%q ' "${run[@]}")

# On a terminal: the line counts up to the sample's 150 frames of 150.
script -qfec "$quoted --out $work/terminal.jsonl" /dev/null >"$work/terminal.txt"
grep -q "monocle 150/150 \[####################\] 100%" "$work/terminal.txt" || {
  echo "FAIL: no finished progress line on the terminal; captured:"
  cat -v "$work/terminal.txt"
  exit 1
}
grep -q "ETA" "$work/terminal.txt" || {
  echo "FAIL: the progress line of a file shows no ETA"
  exit 1
}
[ "$(wc -l <"$work/terminal.jsonl")" -eq 150 ] || {
  echo "FAIL: the run on a terminal did not write 150 decisions"
  exit 1
}

# --quiet on a terminal: no progress line, no summary.
script -qfec "$quoted --quiet --out $work/quiet.jsonl" /dev/null >"$work/quiet.txt"
if grep -q "150/150" "$work/quiet.txt" || grep -q "frames from" "$work/quiet.txt"; then
  echo "FAIL: --quiet still shows progress or the summary; captured:"
  cat -v "$work/quiet.txt"
  exit 1
fi

# Not a terminal: the summary only, no progress line, no carriage return.
"${run[@]}" --out "$work/file.jsonl" 2>"$work/stderr.txt" </dev/null
grep -q "150 frames from" "$work/stderr.txt" || {
  echo "FAIL: no summary on stderr when it is a file"
  exit 1
}
if grep -q "150/150" "$work/stderr.txt" || grep -q $'\r' "$work/stderr.txt"; then
  echo "FAIL: progress written to a stderr that is not a terminal:"
  cat -v "$work/stderr.txt"
  exit 1
fi
echo "progress: on a terminal only, finished at 150/150; off with --quiet and off a terminal"
