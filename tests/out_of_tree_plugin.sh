#!/usr/bin/env bash
# A plugin built out of the tree from only sdk/ loads when dropped into the
# plugins folder and enabled in the YAML. Usage: out_of_tree_plugin.sh
# <source dir> <monocle binary> <real plugin folder> <sample video>
set -euo pipefail
source_dir=$1 host=$2 plugins=$3 video=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Build the example with nothing but sdk/ (a copy, so no host file can leak in).
cp -r "$source_dir/sdk" "$work/sdk"
cmake -S "$source_dir/sdk/examples/edge_density_agent" -B "$work/build" \
  -DMONOCLE_SDK_DIR="$work/sdk" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"

# Drop it into a folder of its own; the shipped agents come from the shipped
# folder, searched after the given one.
mkdir -p "$work/plugins"
cp "$work/build/monocle_agent_edge_density.so" "$work/plugins/"
nm -D --defined-only "$work/plugins/monocle_agent_edge_density.so" | grep -c " T monocle_agent_entry_v1$" >/dev/null

"$host" plugins --plugin-path "$work/plugins" > "$work/plugins.txt"
grep -qE "^edge_density 0\.1\.0 \(ABI [0-9]+\)" "$work/plugins.txt"

cat > "$work/ontology.yaml" <<YAML
version: 1
agents:
  appearance_variation: {}
  edge_density:
    weight: 1.0
    params:
      edge_share_below: 0.05
YAML
"$host" run --config "$work/ontology.yaml" --plugin-path "$work/plugins" --source "$video" \
  --out "$work/out.jsonl" --max-frames 10 --log-level warn
lines=$(wc -l < "$work/out.jsonl")
[ "$lines" -eq 10 ] || { echo "expected 10 decisions, got $lines"; exit 1; }
grep -q '"edge_density":{' "$work/out.jsonl" || { echo "edge_density missing from decisions"; exit 1; }
grep -q '"edge_share":' "$work/out.jsonl" || { echo "edge_density diagnostics missing"; exit 1; }
echo "out-of-tree plugin: built from sdk/ only, listed, loaded and run on 10 frames"
