#!/usr/bin/env bash
# How fast monocle starts: for `--version`, `plugins`, `check` and a run of
# the bundled sample to its first decision (--max-frames 1), the shared
# objects the process loads (the dynamic loader's own count, LD_DEBUG=files)
# and the median user+system CPU and wall time of RUNS runs; then the time to
# first frame (the summary's first_frame_ms, from when the source began to
# open) per source kind: a video file, an image folder, a GStreamer pipeline.
#   bench/start_time.sh [RUNS] [BUILD DIR]   # from the repository root
set -euo pipefail
runs=${1:-7}
build=${2:-build}
host=$build/bin/monocle
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
[ -x "$host" ] || { echo "start_time: $host missing: build first (ninja -C $build)" >&2; exit 1; }
python3 - "$host" "$runs" "$work" <<'PY'
import os, re, statistics, struct, subprocess, sys, time, zlib, json
host, runs, work = sys.argv[1], int(sys.argv[2]), sys.argv[3]
sample = "tests/data/sample"
config = ["--config", "config/ontology.yaml"]
run = [host, "run", *config, "--imu", f"{sample}/imu.csv", "--out", "/dev/null", "--quiet",
       "--max-frames", "1"]
commands = {
    "monocle --version": [host, "--version"],
    "monocle plugins": [host, "plugins"],
    "monocle check -c config/ontology.yaml": [host, "check", *config],
    "monocle run (sample, to the first decision)": [*run, "--source", f"{sample}/video.avi"],
}

def objects(argv):
    """Shared objects the dynamic loader mapped for argv (its own log)."""
    done = subprocess.run(argv, env={**os.environ, "LD_DEBUG": "files"},
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    return len(set(re.findall(r"file=(\S+) \[\d+\];  generating link map", done.stderr)))

def timed(argv):
    """(user+sys CPU s, wall s) of one run of argv."""
    start = time.monotonic()
    process = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(process.pid, 0)
    wall = time.monotonic() - start
    if status != 0:
        sys.exit(f"start_time: {' '.join(argv)} failed ({status})")
    return usage.ru_utime + usage.ru_stime, wall

print(f"| command | shared objects | CPU ms (median of {runs}) | wall ms (median) |")
print("|---|---|---|---|")
for name, argv in commands.items():
    count = objects(argv)
    times = [timed(argv) for _ in range(runs)]
    cpu = statistics.median(t[0] for t in times) * 1e3
    wall = statistics.median(t[1] for t in times) * 1e3
    print(f"| `{name}` | {count} | {cpu:.0f} | {wall:.0f} |")

# An image folder: 30 grey 320x240 PNGs, written here without any codec library.
def png(path, width, height, shade):
    row = b"\x00" + bytes((shade + x) % 256 for x in range(width))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    with open(path, "wb") as out:
        out.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
                  + chunk(b"IDAT", zlib.compress(row * height)) + chunk(b"IEND", b""))
folder = os.path.join(work, "images")
os.mkdir(folder)
for i in range(30):
    png(os.path.join(folder, f"{i:04d}.png"), 320, 240, i * 8)

sources = {
    "video file (sample, 320x240 MJPEG .avi)": ["--source", f"{sample}/video.avi"],
    "image folder (30 PNG, 320x240)": ["--source", folder, "--fps", "15"],
    "GStreamer pipeline (videotestsrc)": [
        "--source", "videotestsrc num-buffers=30 ! videoconvert ! appsink"],
}
print()
# first_frame_ms is from the summary (a build before it had none: "-"); the
# wall time is the whole process, start to first decision to exit.
print(f"| source | first_frame_ms (median of {runs}) | min-max | whole run, wall ms (median) |")
print("|---|---|---|---|")
summary = os.path.join(work, "summary.json")
for name, args in sources.items():
    values, walls = [], []
    for _ in range(runs):
        walls.append(timed([*run, *args, "--summary", summary])[1] * 1e3)
        first = json.load(open(summary)).get("first_frame_ms")
        if first is not None:
            values.append(first)
    first = (f"{statistics.median(values):.1f} | {min(values):.1f}-{max(values):.1f}"
             if values else "- | -")
    print(f"| {name} | {first} | {statistics.median(walls):.0f} |")
PY
