#!/usr/bin/env bash
# The commands that open no source (--version, plugins, check) do not load
# OpenCV's videoio and imgcodecs or GStreamer (some 220 shared objects, a
# quarter of a second): those are the media module's (core/media, opened on
# demand). A run does load them, which shows the check sees them; a missing
# module is an error naming its file. Counted by the dynamic loader itself
# (LD_DEBUG=files), so the check fails if anything links them back in.
#   start_libraries.sh <source dir> <monocle binary>
set -euo pipefail
trap 'echo "$(basename "$0"):$LINENO: failed: $BASH_COMMAND" >&2' ERR
source_dir=$1 host=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
heavy='(^|/)lib(opencv_videoio|opencv_imgcodecs|gst[a-z0-9_.-]*)\.so'

# The shared objects `$@` loaded, one path a line, its output in $work/out.txt.
loaded() {
  if ! LD_DEBUG=files "$@" > "$work/out.txt" 2> "$work/ld.txt"; then
    echo "failed: $*"
    grep -vE '^ +[0-9]+:' "$work/ld.txt" || true
    exit 1
  fi
  sed -nE 's/^ +[0-9]+:\s+file=([^ ]+) \[[0-9]+\];  generating link map$/\1/p' "$work/ld.txt" | sort -u
}

check_light() {
  local name=$1
  shift
  loaded "$@" > "$work/libs.txt"
  count=$(wc -l < "$work/libs.txt")
  [ "$count" -gt 5 ] || { echo "$name: only $count objects seen; is LD_DEBUG working?"; exit 1; }
  if grep -E "$heavy" "$work/libs.txt"; then
    echo "$name loads the media libraries above ($count objects); they belong in the media module"
    exit 1
  fi
  echo "$name: $count shared objects, no videoio/imgcodecs/GStreamer"
}

check_light "monocle --version" "$host" --version
check_light "monocle plugins" "$host" plugins
check_light "monocle check" "$host" check --config "$source_dir/config/ontology.yaml"

# A run does load them: the check above can see them.
sample="$source_dir/tests/data/sample"
loaded "$host" run --source "$sample/video.avi" --imu "$sample/imu.csv" \
  --config "$source_dir/config/ontology.yaml" --max-frames 1 --out "$work/out.jsonl" \
  > "$work/libs.txt"
grep -qE '(^|/)libopencv_videoio\.so' "$work/libs.txt" || {
  echo "a run did not load libopencv_videoio: the check cannot see it"
  exit 1
}
grep -qE '(^|/)libmonocle_media\.so' "$work/libs.txt" || { echo "a run did not load the media module"; exit 1; }
echo "monocle run: $(wc -l < "$work/libs.txt") shared objects, the media module among them"

# Without the module: the run fails naming the file, check still works.
mkdir -p "$work/tree/bin" "$work/tree/lib/monocle"
cp "$host" "$work/tree/bin/monocle"
ln -s "$(cd "$(dirname "$host")/../lib/monocle/plugins" && pwd)" "$work/tree/lib/monocle/plugins"
"$work/tree/bin/monocle" check --config "$source_dir/config/ontology.yaml" > /dev/null
if "$work/tree/bin/monocle" run --source "$sample/video.avi" --imu "$sample/imu.csv" \
  --config "$source_dir/config/ontology.yaml" --max-frames 1 --out "$work/missing.jsonl" \
  2> "$work/missing.err"; then
  echo "a run without the media module succeeded"
  exit 1
fi
grep -q "$work/tree/lib/monocle/libmonocle_media.so.*media module" "$work/missing.err" || {
  echo "the error does not name the missing module:"
  cat "$work/missing.err"
  exit 1
}
echo "without the module: $(grep -m1 libmonocle_media "$work/missing.err")"
