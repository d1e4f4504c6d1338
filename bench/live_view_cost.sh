#!/usr/bin/env bash
# What `monocle run --serve` costs with one page connected: the real binary
# on the bundled sample at file speed, run plain and with --serve and a
# client reading every update (tests/web/watch.mjs, in its own process, like
# a browser), interleaved, REPETITIONS times; prints monocle's own median CPU
# ms per frame (from its summary) for each and the ratio.
# With --realtime the clip is paced at its frame rate (15 fps), as a camera
# would be, and the page gets a picture of nearly every frame.
#   bench/live_view_cost.sh [REPETITIONS] [--realtime]   # from the repository root
set -euo pipefail
repetitions=${1:-5}
pace=${2:-}
host=build/bin/monocle
work=$(mktemp -d)
watcher=
trap '[ -n "$watcher" ] && kill "$watcher" 2>/dev/null; rm -rf "$work"' EXIT
[ -d tests/web/node_modules ] || {
  echo "live_view_cost: tests/web/node_modules missing: run tools/install-deps.sh" >&2
  exit 1
}
run=("$host" run --config config/ontology.yaml --source tests/data/sample/video.avi
  --imu tests/data/sample/imu.csv --plugin-path build/lib/monocle/plugins --out /dev/null --quiet ${pace:+"$pace"})
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
for rep in $(seq "$repetitions"); do
  "${run[@]}" --summary "$work/plain.$rep.json" 2>/dev/null
  port=$(free_port)
  node tests/web/watch.mjs "$port" >"$work/watch.$rep.txt" &
  watcher=$!
  "${run[@]}" --serve "127.0.0.1:$port" --summary "$work/serve.$rep.json" 2>/dev/null
  wait "$watcher"
  watcher=
done
python3 - "$work" "$repetitions" <<'PY'
import json, statistics, sys
work, n = sys.argv[1], int(sys.argv[2])
def load(kind):
    return [json.load(open(f"{work}/{kind}.{i}.json")) for i in range(1, n + 1)]
plain, serve = load("plain"), load("serve")
p = statistics.median(s["cpu_ms_per_frame"] for s in plain)
s = statistics.median(s["cpu_ms_per_frame"] for s in serve)
pictures = statistics.median(s["live_view"]["pictures"] for s in serve)
dropped = statistics.median(s["live_view"]["dropped"] for s in serve)
print(f"plain            {p:6.2f} CPU ms/frame")
print(f"--serve, 1 page  {s:6.2f} CPU ms/frame  (median {pictures:.0f} pictures, {dropped:.0f} dropped)")
print(f"ratio            {s / p:6.2f}")
PY
