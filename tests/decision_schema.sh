#!/usr/bin/env bash
# The decision lines of a real run on the bundled sample against
# docs/schema/decision.schema.json; then lines broken on purpose (a required
# field missing, a wrong type, a key the format does not have, a wrong schema
# number) must each fail, so the first check cannot pass vacuously. The valid
# case also checks lines with the optional "inputs" (a live --odometry on a
# UDP port a python3 sender feeds).
#   decision_schema.sh <source dir> <monocle binary> <plugin folder> valid|broken
set -euo pipefail
source_dir=$1 host=$2 plugins=$3 mode=$4
schema="$source_dir/docs/schema/decision.schema.json"
validate="$source_dir/tests/validate_json_lines.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The Debian package (python3-jsonschema) serves /usr/bin/python3; another
# python3 first on PATH may have the module from elsewhere, or not at all.
python=
for candidate in python3 /usr/bin/python3; do
  if command -v "$candidate" >/dev/null && "$candidate" -c "import jsonschema" 2>/dev/null; then
    python=$candidate
    break
  fi
done
[ -n "$python" ] || {
  echo "FAIL: no python3 with the jsonschema module (Debian: python3-jsonschema, see tools/install-deps.sh)"
  exit 1
}

frames=()
[ "$mode" = broken ] && frames=(--max-frames 20)
"$host" run --config "$source_dir/config/ontology.yaml" \
  --source "$source_dir/tests/data/sample/video.avi" --imu "$source_dir/tests/data/sample/imu.csv" \
  --plugin-path "$plugins" --out "$work/decisions.jsonl" --log-level error "${frames[@]}" 2>"$work/stderr"

case "$mode" in
  valid)
    [ "$(wc -l <"$work/decisions.jsonl")" -eq 150 ] || {
      echo "FAIL: expected 150 decision lines from the sample"
      exit 1
    }
    "$python" "$validate" "$schema" "$work/decisions.jsonl"
    port=$("$python" -c 'import socket; s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
    "$python" -c '
import json, socket, sys, time
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
for i in range(1500):  # 30 s at most; stopped when the run is over
    s.sendto(json.dumps({"t": i * 0.02, "speed_mps": 0.5}).encode(), ("127.0.0.1", int(sys.argv[1])))
    time.sleep(0.02)
' "$port" &
    sender=$!
    "$host" run --config "$source_dir/config/ontology.yaml" \
      --source "$source_dir/tests/data/sample/video.avi" --plugin-path "$plugins" \
      --odometry "udp://127.0.0.1:$port" --realtime --max-frames 20 \
      --out "$work/live.jsonl" --log-level error 2>"$work/stderr"
    kill "$sender"
    grep -q '"inputs":{"odometry_age_ms":[0-9]' "$work/live.jsonl" || {
      echo "FAIL: no line with a live input's age: $(head -c 400 "$work/live.jsonl")"
      exit 1
    }
    "$python" "$validate" "$schema" "$work/live.jsonl"
    ;;
  broken)
    "$python" "$validate" "$schema" "$work/decisions.jsonl" >/dev/null  # the real lines pass
    expect_invalid() {
      local what=$1 program=$2
      "$python" -c "
import json, sys
for text in open(sys.argv[1]):
    line = json.loads(text)
    $program
    print(json.dumps(line))
" "$work/decisions.jsonl" >"$work/broken.jsonl"
      if "$python" "$validate" "$schema" "$work/broken.jsonl" >"$work/report" 2>&1; then
        echo "FAIL: a line with $what passed validation"
        exit 1
      fi
      echo "rejected: $what ($(head -n 1 "$work/report"))"
    }
    expect_invalid "no 'frame'" "del line['frame']"
    expect_invalid "no 'schema'" "del line['schema']"
    expect_invalid "schema 1" "line['schema'] = 1"
    expect_invalid "no 'decision'" "del line['decision']"
    expect_invalid "an unknown decision word" "line['decision'] = 'maybe'"
    expect_invalid "unknown with an agent chosen" "line['decision'] = 'unknown'; line['obstacle'] = False"
    expect_invalid "obstacle true but decision clear" "line['decision'] = 'clear'; line['obstacle'] = True"
    expect_invalid "a string for 'obstacle'" "line['obstacle'] = 'yes'"
    expect_invalid "an unknown top-level key" "line['extra'] = 1"
    expect_invalid "no 'runner_up' in 'why'" "del line['why']['runner_up']"
    expect_invalid "an agent without 'ran'" "del line['agents']['optical_flow']['ran']"
    expect_invalid "an agent with an unknown key" "line['agents']['optical_flow']['colour'] = 'red'"
    expect_invalid "a region of three numbers" "line['agents']['appearance_variation']['region'] = [0, 0, 5]"
    expect_invalid "a confidence above 1" "line['confidence'] = 1.5"
    expect_invalid "an input age that is a string" "line['inputs'] = {'imu_age_ms': 'soon'}"
    expect_invalid "a negative input age" "line['inputs'] = {'odometry_age_ms': -1}"
    expect_invalid "an unknown input" "line['inputs'] = {'gps_age_ms': 3.0}"
    ;;
  *)
    echo "usage: $0 <source dir> <monocle binary> <plugin folder> valid|broken" >&2
    exit 2
    ;;
esac
