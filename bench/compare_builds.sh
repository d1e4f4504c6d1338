#!/usr/bin/env bash
# Two builds side by side: the real binary of each on the same clips with the
# same ontology, both schedules, interleaved REPETITIONS times (the machine is
# shared and noisy: only what ran side by side is compared). Prints each
# build's median CPU ms per frame (from monocle's summary), the ratio new/old,
# and the frames whose obstacle decision differs; a change meant to keep the
# answers shows 0 there. Each build runs its own plugins (BUILD/lib/monocle/plugins).
#   bench/compare_builds.sh OLD_BUILD NEW_BUILD [REPETITIONS] [ONTOLOGY]
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: bench/compare_builds.sh OLD_BUILD NEW_BUILD [REPETITIONS] [ONTOLOGY]" >&2; exit 2; }
old=$1 new=$2 repetitions=${3:-3} ontology=${4:-config/ontology.yaml}
for build in "$old" "$new"; do
  [ -x "$build/bin/monocle" ] || { echo "compare_builds: no $build/bin/monocle (build it first)" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=bench/run_clips.sh
source bench/run_clips.sh
[ -d "$data/drone_corridor/episode_01/frames" ] &&
  clips+=("drone_corridor_01|--source $data/drone_corridor/episode_01/frames --fps 5 --camera eval/cameras/drone_corridor.yaml")
for clip in "${clips[@]}"; do
  name=${clip%%|*}
  read -r -a args <<<"${clip#*|}"
  for schedule in adaptive all-threads; do
    for rep in $(seq "$repetitions"); do
      for side in old new; do
        build=$old
        [ "$side" = new ] && build=$new
        tag="$name.$schedule.$side.$rep"
        "$build/bin/monocle" run --config "$ontology" "${args[@]}" \
          --plugin-path "$build/lib/monocle/plugins" --schedule "$schedule" --quiet \
          --out "$work/$tag.jsonl" --summary "$work/$tag.json" 2>/dev/null
      done
    done
  done
done
python3 - "$work" "$repetitions" "${clips[@]%%|*}" <<'PY'
import json, statistics, sys
work, n, names = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
def decisions(tag):
    return [json.loads(line).get("obstacle") for line in open(f"{work}/{tag}.jsonl")]
def cpu(tag):
    summary = json.load(open(f"{work}/{tag}.json"))
    return 1000.0 * summary["cpu_s"] / max(1, summary["frames"])
print("| clip | schedule | frames | old CPU ms/frame | new CPU ms/frame | new / old | decisions differing |")
print("|---|---|---|---|---|---|---|")
totals = {}
for name in names:
    for schedule in ("adaptive", "all-threads"):
        old = statistics.median(cpu(f"{name}.{schedule}.old.{r}") for r in range(1, n + 1))
        new = statistics.median(cpu(f"{name}.{schedule}.new.{r}") for r in range(1, n + 1))
        a, b = decisions(f"{name}.{schedule}.old.1"), decisions(f"{name}.{schedule}.new.1")
        differing = sum(x != y for x, y in zip(a, b)) + abs(len(a) - len(b))
        total = totals.setdefault(schedule, [0.0, 0.0, 0])
        total[0] += old * len(a)
        total[1] += new * len(a)
        total[2] += len(a)
        print(f"| {name} | {schedule} | {len(a)} | {old:.2f} | {new:.2f} | {new / old:.2f} | {differing} |")
for schedule, (old, new, frames) in totals.items():
    print(f"| **all clips** | {schedule} | {frames} | {old / frames:.2f} | {new / frames:.2f} | "
          f"{new / old:.2f} | |")
PY
