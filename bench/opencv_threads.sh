#!/usr/bin/env bash
# What host.opencv_threads changes: the real binary on each clip with
# opencv_threads 1 (each OpenCV call on the agent's worker, the default) and
# 0 (OpenCV's own pool over every core), both schedules, interleaved,
# REPETITIONS times; prints monocle's median CPU ms per frame and wall fps
# (from its summary) for each, and the ratios. The decisions must not change
# (OpenCV's results do not depend on its thread count): the script checks.
#   bench/opencv_threads.sh [REPETITIONS]   # from the repository root, after a build
set -euo pipefail
repetitions=${1:-3}
host=build/bin/monocle
work=$(mktemp -d)
trap 'rm -rf "$work" config/.opencv-threads-0.yaml config/.opencv-threads-1.yaml' EXIT
for threads in 0 1; do
  sed "s/^  opencv_threads: .*/  opencv_threads: $threads/" config/ontology.yaml >"config/.opencv-threads-$threads.yaml"
done
# shellcheck source=bench/run_clips.sh
source bench/run_clips.sh
for clip in "${clips[@]}"; do
  name=${clip%%|*}
  read -r -a args <<<"${clip#*|}"
  for schedule in adaptive all-threads; do
    for rep in $(seq "$repetitions"); do
      for threads in 1 0; do
        tag="$name.$schedule.$threads.$rep"
        "$host" run --config "config/.opencv-threads-$threads.yaml" "${args[@]}" \
          --plugin-path build/lib/monocle/plugins --schedule "$schedule" --quiet \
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
print("| clip | schedule | CPU ms/frame, opencv_threads 1 | CPU ms/frame, 0 | ratio 1 / 0 | fps 1 | fps 0 | decisions identical |")
print("|---|---|---|---|---|---|---|---|")
for name in names:
    for schedule in ("adaptive", "all-threads"):
        row = {}
        for threads in ("1", "0"):
            runs = [json.load(open(f"{work}/{name}.{schedule}.{threads}.{i}.json")) for i in range(1, n + 1)]
            row[threads] = (statistics.median(r["cpu_ms_per_frame"] for r in runs),
                            statistics.median(r["fps"] for r in runs))
        same = decisions(f"{name}.{schedule}.1.1") == decisions(f"{name}.{schedule}.0.1")
        print(f"| {name} | {schedule} | {row['1'][0]:.2f} | {row['0'][0]:.2f} | "
              f"{row['1'][0] / row['0'][0]:.2f} | {row['1'][1]:.0f} | {row['0'][1]:.0f} | {'yes' if same else 'NO'} |")
PY
