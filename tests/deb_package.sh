#!/usr/bin/env bash
# The Debian packages, installed the way a user would: cpack builds monocle
# and monocle-dev from the build tree, apt-get installs both (their
# dependencies are installed already), the installed host runs the installed
# sample with the installed default ontology, an agent and a program that
# embeds the host (docs/examples/embed) build against the installed CMake
# package, and both packages are purged again.
# Skipped (exit 77) unless run as root with apt-get, or when a monocle package
# is installed already (the test never replaces a user's installation).
#   deb_package.sh <source dir> <build dir>
set -euo pipefail
# A check that fails says where, not only that the script stopped.
trap 'echo "$(basename "$0"):$LINENO: failed: $BASH_COMMAND" >&2' ERR
source_dir=$1 build_dir=$2
if [ "$(id -u)" -ne 0 ] || ! command -v apt-get > /dev/null || ! command -v cpack > /dev/null; then
  echo "skipped: needs root, apt-get and cpack"; exit 77
fi
if dpkg -s monocle > /dev/null 2>&1 || dpkg -s monocle-dev > /dev/null 2>&1; then
  echo "skipped: a monocle package is installed already"; exit 77
fi
work=$(mktemp -d)
cleanup() {
  apt-get purge -y -qq monocle-dev monocle > /dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

(cd "$build_dir" && cpack -G DEB -B "$work/packages" > "$work/cpack.log" 2>&1)
runtime=$(ls "$work"/packages/monocle_*.deb)
dev=$(ls "$work"/packages/monocle-dev_*.deb)
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$runtime" "$dev" \
  > "$work/apt.log" 2>&1 || { cat "$work/apt.log"; exit 1; }

/usr/bin/monocle --version | grep -c "^monocle 0\." >/dev/null
[ -f /usr/lib/monocle/plugins/monocle_agent_optical_flow.so ]
[ -f /usr/lib/monocle/libmonocle_media.so ]  # the media module, opened on demand
sample=/usr/share/monocle/sample
(cd "$work" && /usr/bin/monocle run --source "$sample/video.avi" --imu "$sample/imu.csv" \
   --camera "$sample/camera.yaml" --out "$work/out.jsonl" 2> "$work/run.err")
grep -q "using /usr/share/monocle/config/ontology.yaml" "$work/run.err"
[ "$(wc -l < "$work/out.jsonl")" -eq 150 ]

cp -r "$source_dir/sdk/examples/edge_density_agent" "$work/agent"
cmake -S "$work/agent" -B "$work/agent-build" > "$work/agent.log"
cmake --build "$work/agent-build" >> "$work/agent.log"
nm -D --defined-only "$work/agent-build/monocle_agent_edge_density.so" | grep -c " T monocle_agent_entry_v1$" >/dev/null

# The host as a library: monocle carries libmonocle.so.0, monocle-dev its
# header, the .so link and the CMake target; the embedding example builds
# against the installed package and runs.
dpkg -L monocle | grep -c '/usr/lib/libmonocle.so.0$' >/dev/null
dpkg -L monocle-dev | grep -c '/usr/lib/libmonocle.so$' >/dev/null
dpkg -L monocle-dev | grep -c '/usr/include/monocle/host/host.hpp$' >/dev/null
cmake -S "$source_dir/docs/examples/embed" -B "$work/embed-build" > "$work/embed.log"
cmake --build "$work/embed-build" >> "$work/embed.log"
(cd "$work" && "$work/embed-build/embed" > "$work/embed.out" 2> "$work/embed.err") \
  || { echo "the embedding example failed:"; cat "$work/embed.err"; exit 1; }
grep -q "^150 frames, " "$work/embed.out"
[ "$(grep -c '^frame ' "$work/embed.out")" -eq 170 ]

apt-get purge -y -qq monocle-dev monocle > "$work/purge.log" 2>&1
[ ! -e /usr/bin/monocle ] || { echo "purge left /usr/bin/monocle"; exit 1; }
echo "deb: monocle and monocle-dev built, installed with apt-get, run on the sample, an agent and the embedding example built with find_package(monocle), purged"
