#!/usr/bin/env bash
# `cmake --install` into a prefix gives a working monocle: the host runs the
# installed sample with the installed default ontology (no --config), a moved
# prefix still works (everything is found relative to bin/), and an agent
# builds against the installed CMake package with find_package(monocle) and
# with pkg-config, and runs beside the shipped agents.
#   install_tree.sh <source dir> <build dir>
set -euo pipefail
# A check that fails says where, not only that the script stopped.
trap 'echo "$(basename "$0"):$LINENO: failed: $BASH_COMMAND" >&2' ERR
source_dir=$1 build_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
for path in bin/monocle bin/monocle-agent-runner bin/scenegen lib/monocle/plugins/monocle_agent_optical_flow.so \
            lib/monocle/libmonocle_media.so \
            share/monocle/config/ontology.yaml share/monocle/config/calibration.yaml \
            share/monocle/config/examples share/monocle/sample/video.avi \
            include/monocle/agent_abi.h include/monocle/sdk/agent_plugin.hpp \
            lib/cmake/monocle/monocleConfig.cmake lib/cmake/monocle/monocleConfigVersion.cmake \
            lib/pkgconfig/monocle-sdk.pc share/doc/monocle/README.md \
            lib/libmonocle.so.0 lib/libmonocle.so include/monocle/host/host.hpp \
            lib/pkgconfig/monocle-host.pc; do
  [ -e "$work/prefix/$path" ] || { echo "install lacks $path"; exit 1; }
done

# Relocated, run from a folder with no monocle.yaml: the installed default is used and named.
mv "$work/prefix" "$work/moved"
sample="$work/moved/share/monocle/sample"
mkdir "$work/elsewhere"
(cd "$work/elsewhere" && "$work/moved/bin/monocle" run --source "$sample/video.avi" \
   --imu "$sample/imu.csv" --camera "$sample/camera.yaml" --out "$work/out.jsonl" \
   2> "$work/run.err" > /dev/null)
grep -q "using $work/moved/share/monocle/config/ontology.yaml (the installed default)" "$work/run.err" \
  || { echo "the run did not say which ontology it used:"; cat "$work/run.err"; exit 1; }
lines=$(wc -l < "$work/out.jsonl")
[ "$lines" -eq 150 ] || { echo "expected 150 decisions, got $lines"; exit 1; }
grep -q '"arbiter":"fused"' "$work/out.jsonl" || { echo "the installed default did not decide with fused"; exit 1; }
"$work/moved/bin/monocle" --version | grep -c "^monocle 0\." >/dev/null

# A ./monocle.yaml in the working folder wins over the installed default.
printf 'version: 1\nagents:\n  appearance_variation: {}\n' > "$work/elsewhere/monocle.yaml"
(cd "$work/elsewhere" && "$work/moved/bin/monocle" check 2> "$work/check.err" > "$work/check.out")
grep -q "using monocle.yaml (the working folder's)" "$work/check.err"
grep -q "1 agent(s) enabled" "$work/check.out"

# An agent built against the installed package with find_package(monocle).
cp -r "$source_dir/sdk/examples/edge_density_agent" "$work/agent"
cmake -S "$work/agent" -B "$work/agent-build" -DCMAKE_PREFIX_PATH="$work/moved" > "$work/agent.log"
grep -q "CMAKE_BUILD_TYPE:STRING=Release" "$work/agent-build/CMakeCache.txt" \
  || { echo "the package did not default the agent's build to Release"; exit 1; }
cmake --build "$work/agent-build" >> "$work/agent.log"
nm -D --defined-only "$work/agent-build/monocle_agent_edge_density.so" | grep -c " T monocle_agent_entry_v1$" >/dev/null
[ "$(nm -D --defined-only "$work/agent-build/monocle_agent_edge_density.so" | grep -c ' T ')" -eq 1 ] \
  || { echo "the agent exports more than its entry point"; exit 1; }

# And with pkg-config, the way a non-CMake build would.
export PKG_CONFIG_PATH="$work/moved/lib/pkgconfig"
g++ -std=c++20 -O2 -shared -fPIC -fvisibility=hidden $(pkg-config --cflags monocle-sdk) \
  $(pkg-config --cflags opencv4) "$work/agent/edge_density_agent.cpp" -o "$work/pc_agent.so" \
  -Wl,-z,defs -Wl,--version-script="$(pkg-config --variable=agent_map monocle-sdk)" \
  $(pkg-config --libs opencv4) 2> "$work/pkg-config-build.log"
nm -D --defined-only "$work/pc_agent.so" | grep -c " T monocle_agent_entry_v1$" >/dev/null

# Dropped beside the installed agents, it runs with them.
plugins="$work/moved/lib/monocle/plugins"
cp "$work/agent-build/monocle_agent_edge_density.so" "$plugins/"
printf 'version: 1\nagents:\n  optical_flow: {}\n  edge_density: {}\n' > "$work/both.yaml"
"$work/moved/bin/monocle" run --config "$work/both.yaml" --source "$sample/video.avi" \
  --max-frames 5 --out "$work/both.jsonl" --quiet
grep -q '"edge_density":{' "$work/both.jsonl" && grep -q '"optical_flow":{' "$work/both.jsonl"

# libmonocle exports its public API only (monocle::host), nothing of the
# role libraries linked inside it.
leaked=$(nm -D --defined-only -C "$work/moved/lib/libmonocle.so.0" | awk '{$1=""; $2=""; print}' \
  | grep -v -E '^  (monocle::host::|typeinfo for monocle::host::|typeinfo name for monocle::host::|vtable for monocle::host::)' || true)
[ -z "$leaked" ] || { echo "libmonocle exports more than monocle::host:"; echo "$leaked" | head; exit 1; }
objdump -p "$work/moved/lib/libmonocle.so.0" | grep -c "SONAME *libmonocle.so.0" >/dev/null

# A program that embeds the host, docs/examples/embed, built against the
# relocated prefix: it finds the installed ontology, sample and plugins
# relative to the library, pulls the sample's decisions and pushes frames.
cmake -S "$source_dir/docs/examples/embed" -B "$work/embed-build" -DCMAKE_PREFIX_PATH="$work/moved" \
  > "$work/embed.log"
cmake --build "$work/embed-build" >> "$work/embed.log"
(cd "$work/elsewhere" && "$work/embed-build/embed" > "$work/embed.out" 2> "$work/embed.err") \
  || { echo "the embedding example failed:"; cat "$work/embed.err"; exit 1; }
[ "$(grep -c '^frame ' "$work/embed.out")" -eq 170 ] \
  || { echo "expected 150 pulled and 20 pushed decisions:"; cat "$work/embed.out"; exit 1; }
grep -q "^150 frames, " "$work/embed.out"
# As many obstacle frames as `monocle run` found on the sample above
# (test_host_library compares every field).
cli_obstacles=$(grep -c '"decision":"obstacle"' "$work/out.jsonl")
embed_obstacles=$(grep '^frame ' "$work/embed.out" | sed -n '1,150p' | grep -c ' obstacle ')
[ "$cli_obstacles" -eq "$embed_obstacles" ] \
  || { echo "monocle run found $cli_obstacles obstacle frames, the embedded host $embed_obstacles"; exit 1; }
# And with pkg-config.
g++ -std=c++20 -O2 "$source_dir/docs/examples/embed/embed.cpp" -o "$work/pc_embed" \
  $(pkg-config --cflags --libs monocle-host) -Wl,-rpath,"$work/moved/lib" 2> "$work/pc-embed.log"
"$work/pc_embed" > "$work/pc_embed.out" 2> "$work/pc_embed.err"
grep -q "^150 frames, " "$work/pc_embed.out"
echo "install: layout complete, relocatable, default ontology found and named, an agent built with find_package(monocle) and with pkg-config runs beside the shipped ones, libmonocle exports only monocle::host and the embedding example runs against it"
