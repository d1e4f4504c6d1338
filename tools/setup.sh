#!/usr/bin/env bash
# One command from a fresh Debian bookworm machine (as root) to a first run:
# installs what is missing, builds (Release), and runs the host on the
# bundled sample clip, no camera needed.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
# The host and its agents only (tools/run-tests.sh builds the tests and benchmarks).
echo "setup: building the host, scenegen and the shipped agents (Release); about 4 minutes on" \
  "2 cores from scratch, seconds when up to date"
start=$(date +%s)
tools/build.sh host
echo "setup: built in $(( $(date +%s) - start )) s; running the host on the bundled sample"
mkdir -p out
build/bin/monocle run --config config/ontology.yaml \
  --source tests/data/sample/video.avi --imu tests/data/sample/imu.csv \
  --camera tests/data/sample/camera.yaml \
  --out out/sample-decisions.jsonl --summary out/sample-summary.json \
  --messages out/sample-messages.jsonl --log-level warn
echo "decisions: $(pwd)/out/sample-decisions.jsonl (one JSON object per frame)"
echo "summary:   $(pwd)/out/sample-summary.json; messages: $(pwd)/out/sample-messages.jsonl"
