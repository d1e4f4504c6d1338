#!/usr/bin/env bash
# The decision lines carrying ABI revision 2's typed answers (distance, focus
# of expansion, free-space boundary, from the geometry probe test plugin)
# validate against docs/schema/decision.schema.json, and carry those fields.
set -euo pipefail
source_dir=$1 host=$2 plugins=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python=/usr/bin/python3
"$python" -c "import jsonschema" 2>/dev/null || python=python3
printf 'version: 1\ncamera: {height_m: 0.8, hfov_deg: 60}\nagents:\n  geometry_probe: {}\n' \
  >"$work/ontology.yaml"
"$host" run --config "$work/ontology.yaml" --plugin-path "$plugins" \
  --source "$source_dir/tests/data/sample/video.avi" --max-frames 10 \
  --out "$work/decisions.jsonl" --log-level error
for field in '"distance_m":' '"foe":' '"free_space_m":'; do
  grep -q "$field" "$work/decisions.jsonl" || {
    echo "FAIL: no $field in the decision lines"
    exit 1
  }
done
"$python" "$source_dir/tests/validate_json_lines.py" "$source_dir/docs/schema/decision.schema.json" \
  "$work/decisions.jsonl"
