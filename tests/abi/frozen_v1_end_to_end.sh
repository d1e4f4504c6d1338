#!/usr/bin/env bash
# The revision-1 fixture plugin (built against the frozen headers in
# tests/abi/v1) loads beside the shipped agents and takes part in a run of the
# real binary. Usage: frozen_v1_end_to_end.sh <monocle binary>
# <real plugin folder> <frozen plugin file> <sample video>
set -euo pipefail
host=$1 plugins=$2 frozen=$3 video=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A folder of its own: the shipped agents come from the shipped folder,
# searched after the given one ($plugins is that folder).
mkdir -p "$work/plugins"
cp "$frozen" "$work/plugins/"
nm -D --defined-only "$work/plugins/$(basename "$frozen")" | grep -q " T monocle_agent_entry_v1$"

"$host" plugins --plugin-path "$work/plugins" > "$work/plugins.txt"
grep -q "^frozen_v1 1.0.0 (ABI 1)" "$work/plugins.txt" ||
  { echo "frozen_v1 not listed:"; cat "$work/plugins.txt"; exit 1; }

cat > "$work/ontology.yaml" <<YAML
version: 1
agents:
  optical_flow: {}
  appearance_variation: {}
  floor_detection: {}
  frozen_v1:
    weight: 1.0
    params:
      dark_below: 255
YAML
"$host" run --config "$work/ontology.yaml" --plugin-path "$work/plugins" --source "$video" \
  --out "$work/out.jsonl" --max-frames 10 --log-level warn
lines=$(wc -l < "$work/out.jsonl")
[ "$lines" -eq 10 ] || { echo "expected 10 decisions, got $lines"; exit 1; }
for agent in optical_flow appearance_variation floor_detection frozen_v1; do
  grep -q "\"$agent\":{" "$work/out.jsonl" || { echo "$agent missing from decisions"; exit 1; }
done
grep -q '"mean_gray":' "$work/out.jsonl" || { echo "frozen_v1 diagnostics missing"; exit 1; }
echo "frozen revision-1 plugin: listed, loaded and run on 10 frames beside the shipped agents"
