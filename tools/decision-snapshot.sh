#!/usr/bin/env bash
# Decisions with the timing taken out, for checking that a change leaves
# behaviour alone: the same JSONL for the same input and config.
#
#   tools/decision-snapshot.sh BUILD_DIR OUT_DIR [ONTOLOGY]  # record: every clip, both schedules
#   tools/decision-snapshot.sh --compare OLD NEW              # exit 0 when every file matches
#
# Recording runs BUILD_DIR/bin/monocle on the bundled sample and on every clip
# of ../shared/data (those present), under the adaptive and the all-threads
# schedule, with ONTOLOGY (config/ontology.yaml by default; another one, say
# with host.isolation: process, compares a setting). Each decision line is kept with every
# "cpu_ms" removed (the only field that depends on the machine's timing), the
# top-level "schema" version removed (so a recording made before lines carried
# it compares equal to one made after) and its keys sorted; the exit code of
# each run is kept beside it.
set -euo pipefail
cd "$(dirname "$0")/.."

die() {
  echo "decision-snapshot: $*" >&2
  exit 2
}

compare() {
  local old=$1 new=$2 differ=0 files=0
  [ -d "$old" ] || die "$old: no such folder"
  [ -d "$new" ] || die "$new: no such folder"
  for before in "$old"/*.jsonl; do
    local name after
    name=$(basename "$before")
    after="$new/$name"
    files=$((files + 1))
    if [ ! -f "$after" ]; then
      echo "MISSING  $name (not in $new)"
      differ=$((differ + 1))
      continue
    fi
    if cmp -s "$before" "$after" && cmp -s "${before%.jsonl}.rc" "${after%.jsonl}.rc"; then
      echo "same     $name ($(wc -l <"$before") frames)"
    else
      local first
      first=$(diff <(cat "$before") <(cat "$after") | grep -m1 -E '^[0-9]' || true)
      echo "DIFFERS  $name (exit $(cat "${before%.jsonl}.rc") -> $(cat "${after%.jsonl}.rc"); first difference at diff line ${first:-?})"
      differ=$((differ + 1))
    fi
  done
  for after in "$new"/*.jsonl; do
    [ -f "$old/$(basename "$after")" ] || {
      echo "NEW      $(basename "$after") (not in $old)"
      differ=$((differ + 1))
    }
  done
  echo "$((files - differ)) of $files runs identical"
  [ "$differ" -eq 0 ]
}

record() {
  local build=$1 out=$2 ontology=${3:-config/ontology.yaml}
  local monocle="$build/bin/monocle"
  [ -f "$ontology" ] || die "$ontology: no such ontology"
  [ -x "$monocle" ] || die "$monocle: not built (run tools/build.sh, or give the build folder)"
  command -v jq >/dev/null || die "jq is needed (apt-get install jq)"
  mkdir -p "$out"
  local shared=../shared/data
  # name|source and options
  local clips=("sample|tests/data/sample/video.avi --imu tests/data/sample/imu.csv")
  [ -d "$shared/castle_simu" ] && clips+=("castle_simu|$shared/castle_simu/frames --fps 10")
  [ -d "$shared/visp_cube_floor" ] &&
    clips+=("visp_cube_floor|$shared/visp_cube_floor/frames --fps 25 --imu $shared/visp_cube_floor/imu.csv")
  [ -f "$shared/cup_plain_wall/cup.mp4" ] && clips+=("cup_plain_wall|$shared/cup_plain_wall/cup.mp4")
  local episode
  for episode in "$shared"/drone_corridor/episode_*/; do
    [ -d "$episode/frames" ] || continue
    # The source's frames are 0.2 s apart (shared/data/README.md).
    clips+=("drone_$(basename "$episode")|${episode}frames --fps 5")
  done
  local clip schedule
  for clip in "${clips[@]}"; do
    local name=${clip%%|*} args=${clip#*|}
    for schedule in adaptive all-threads; do
      local raw="$out/$name.$schedule.raw" rc=0
      # shellcheck disable=SC2086 # the options are words on purpose
      "$monocle" run --config "$ontology" --source $args --schedule "$schedule" \
        --log-level error --out "$raw" 2>"$out/$name.$schedule.stderr" || rc=$?
      jq -c -S 'walk(if type == "object" then del(.cpu_ms) else . end) | del(.schema)' "$raw" \
        >"$out/$name.$schedule.jsonl"
      echo "$rc" >"$out/$name.$schedule.rc"
      rm -f "$raw"
      echo "recorded $name.$schedule ($(wc -l <"$out/$name.$schedule.jsonl") frames, exit $rc)"
    done
  done
}

case "${1:-}" in
  --compare)
    [ $# -eq 3 ] || die "usage: $0 --compare OLD_DIR NEW_DIR"
    compare "$2" "$3"
    ;;
  "" | -h | --help)
    sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'
    ;;
  *)
    [ $# -eq 2 ] || [ $# -eq 3 ] || die "usage: $0 BUILD_DIR OUT_DIR [ONTOLOGY]"
    record "$1" "$2" "${3:-}"
    ;;
esac
