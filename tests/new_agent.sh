#!/usr/bin/env bash
# `monocle new-agent` from an installed prefix makes a project that builds
# against the installed package, passes its own tests (ctest), and runs
# beside the three shipped agents through MONOCLE_PLUGIN_PATH on the
# installed sample; bad names, a non-empty --out and a missing template are
# refused with a message that says what to do.
#   new_agent.sh <build dir>
set -euo pipefail
# A check that fails says where, not only that the script stopped.
trap 'echo "$(basename "$0"):$LINENO: failed: $BASH_COMMAND" >&2' ERR
build_dir=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "new-agent: $*"; exit 1; }

cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
monocle="$work/prefix/bin/monocle"
sample="$work/prefix/share/monocle/sample"
[ -f "$work/prefix/share/monocle/template/CMakeLists.txt" ] || fail "the template is not installed"

# Refusals: exit 2, and the message names the rule or the way out.
refused() {  # <expected text> <args...>
  local expected=$1; shift
  set +e; "$monocle" new-agent "$@" > "$work/refused.out" 2> "$work/refused.err"; local code=$?; set -e
  [ "$code" -eq 2 ] || fail "'new-agent $*' exited $code, not 2"
  grep -qF -- "$expected" "$work/refused.err" || { cat "$work/refused.err"; fail "'new-agent $*' did not say '$expected'"; }
}
cd "$work"
refused "use lower-case letters, digits and single _" Wall-Near
refused "must start with a lower-case letter" 9lives
refused "C++ keyword" class
refused "doubled underscore" wall__near
refused "give the agent's name"
mkdir "$work/full" && touch "$work/full/keep"
refused "is not an empty folder; new-agent never overwrites" wall_near --out "$work/full"
[ -f "$work/full/keep" ] && [ "$(ls -A "$work/full")" = keep ] || fail "the non-empty folder was touched"
refused "no agent template in $work/none" wall_near --template "$work/none" --out "$work/x"
[ ! -e "$work/x" ] || fail "a refused new-agent left $work/x"

# Made from the installed template, into an empty folder that exists.
mkdir "$work/wall_near"
"$monocle" new-agent wall_near --out "$work/wall_near" > "$work/new.out"
grep -q "made agent 'wall_near'" "$work/new.out" || fail "no word of what was made"
project="$work/wall_near"
for file in CMakeLists.txt README.md monocle.yaml src/agent.cpp src/agent.hpp src/plugin.cpp \
            tests/test_agent.cpp tests/test_plugin.cpp tests/scenes.hpp; do
  [ -f "$project/$file" ] || fail "the project lacks $file"
done
if grep -rn '{{' "$project"; then fail "placeholders left unfilled"; fi
grep -q "class WallNearAgent final" "$project/src/agent.hpp" || fail "no class WallNearAgent"
grep -q "find_package(monocle 0.1 REQUIRED)" "$project/CMakeLists.txt"
grep -q "monocle_add_agent(monocle_agent_wall_near" "$project/CMakeLists.txt"

# Builds against the installed package alone, and its own tests pass.
cmake -S "$project" -B "$project/build" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log" \
  || { cat "$work/configure.log"; fail "configure failed"; }
cmake --build "$project/build" -j2 > "$work/build.log" 2>&1 || { cat "$work/build.log"; fail "build failed"; }
if grep -q "warning:" "$work/build.log"; then cat "$work/build.log"; fail "the generated project builds with warnings"; fi
plugin="$project/build/plugins/monocle_agent_wall_near.so"
[ "$(nm -D --defined-only "$plugin" | grep -c ' T ')" -eq 1 ] \
  && nm -D --defined-only "$plugin" | grep -c " T monocle_agent_entry_v1$" >/dev/null \
  || fail "the plugin exports more or other than its entry point"
ctest --test-dir "$project/build" --output-on-failure > "$work/ctest.log" 2>&1 \
  || { cat "$work/ctest.log"; fail "the generated project's tests fail"; }
tests=$(sed -n 's/.*tests passed, 0 tests failed out of \([0-9]*\).*/\1/p' "$work/ctest.log")
[ "${tests:-0}" -ge 8 ] || { cat "$work/ctest.log"; fail "expected at least 8 tests, ran ${tests:-none}"; }

# Beside the shipped agents: found through MONOCLE_PLUGIN_PATH, enabled by
# the project's monocle.yaml (the working folder's, used without --config).
export MONOCLE_PLUGIN_PATH="$project/build/plugins"
"$monocle" plugins wall_near > "$work/plugins.out"
grep -q "unlike_sigmas" "$work/plugins.out" || fail "monocle plugins wall_near shows no parameters"
cd "$project"
"$monocle" run --source "$sample/video.avi" --imu "$sample/imu.csv" --camera "$sample/camera.yaml" \
  --out "$work/decisions.jsonl" --summary "$work/summary.json" 2> "$work/run.err" > /dev/null \
  || { cat "$work/run.err"; fail "the run failed"; }
grep -q "using monocle.yaml (the working folder's)" "$work/run.err" || fail "the project's monocle.yaml was not used"
[ "$(wc -l < "$work/decisions.jsonl")" -eq 150 ] || fail "expected 150 decisions"
python3 - "$work/decisions.jsonl" "$work/summary.json" <<'PY'
import json, sys
lines = [json.loads(line) for line in open(sys.argv[1])]
summary = json.load(open(sys.argv[2]))
agents = {a["id"]: a for a in summary["agents"]}
for agent in ("optical_flow", "appearance_variation", "floor_detection", "wall_near"):
    assert agent in agents, f"{agent} is not in the summary"
    assert all(agent in line["agents"] for line in lines), f"{agent} is missing from a decision line"
new = agents["wall_near"]
assert new["runs"] > 0 and new["failures"] == 0 and not new["quarantined"], new
ran = [line["agents"]["wall_near"] for line in lines if line["agents"]["wall_near"]["ran"]]
assert any(entry.get("distance_m") is not None for entry in ran), "wall_near never measured a distance"
assert all(0.0 <= entry["confidence"] <= 1.0 for entry in ran)
print(f"wall_near ran on {len(ran)} of {len(lines)} frames, chosen on "
      f"{sum(line['agent'] == 'wall_near' for line in lines)}")
PY
echo "new-agent: refusals clear; the project built against the installed package, passed its $tests tests and ran beside the shipped agents"
