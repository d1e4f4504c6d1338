#!/usr/bin/env bash
# Live --imu and --odometry through the real binary, plugins and sample clip
# (--realtime, so the 150 frames take about 10 s):
#   1. --imu mqtt://...: a mosquitto this script starts on a free loopback
#      port; pitch samples published every 50 ms for about 3 s, three
#      malformed ones among them, then silence. While they flow, the decision
#      lines give small ages and floor_detection has the orientation (a
#      confidence above 0); after the timeout the age is null, floor_detection's
#      confidence 0, to the end. The summary counts the samples, the three
#      malformed ones (warned about in one line) and the unknown frames; the
#      silence is warned about once, not per frame;
#   2. --odometry udp://... with --input-timeout 0.3: the same from a python3
#      UDP sender, ages within 0.3 s, exact counts (loopback UDP), a packet
#      sent late dropped and counted as out of order;
#   3. a broker absent at the start, started, killed mid-run and restarted: the
#      run goes to its end with exit 0; the input is unknown, known, unknown
#      and known again; each outage warned about;
#   4. malformed addresses exit 2 naming the flag (a usage error); a UDP port
#      in use exits 2 too (a bad input) naming --odometry.
# No wall-clock time is asserted: states and counts, with margins.
#   live_inputs.sh <source dir> <monocle binary> <plugin folder>
set -euo pipefail
source_dir=$1 host=$2 plugins=$3
work=$(mktemp -d)
broker_pid=
run_pid=
sender_pid=
cleanup() {
  for pid in $run_pid $sender_pid $broker_pid; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}
free_port() { # tcp | udp
  python3 -c 'import socket, sys
kind = socket.SOCK_STREAM if sys.argv[1] == "tcp" else socket.SOCK_DGRAM
s = socket.socket(socket.AF_INET, kind); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])' "$1"
}
# A free loopback port, a mosquitto on it, waiting helpers (needs work, fail).
# shellcheck source=tests/mosquitto_broker.sh
source "$(dirname "$0")/mosquitto_broker.sh"

# Pitch samples, one JSON line each, every 50 ms: COUNT of them (0: until
# killed), with three malformed ones after the tenth.
imu_samples() {
  python3 -u - "$1" <<'PY'
import itertools, json, sys, time
count = int(sys.argv[1])
try:
    for i in itertools.count():
        if count and i >= count:
            break
        print(json.dumps({"t": i * 0.05, "pitch_deg": -20.0, "roll_deg": 0.5}), flush=True)
        if i == 10:
            for bad in ["not json", '{"t": 1.0, "pitch_deg": 120}', '{"t": 1.0}']:
                print(bad, flush=True)
        time.sleep(0.05)
except BrokenPipeError:  # mosquitto_pub stopped (the broker killed): so do we
    sys.stderr.close()
PY
}
# Publishes pitch samples on TOPIC in the background (sender_pid): COUNT, 0 for ever.
publish_imu() {
  imu_samples "$2" | mosquitto_pub -h 127.0.0.1 -p "$port" -t "$1" -l &
  sender_pid=$!
}
stop_sender() {
  kill "$sender_pid" 2>/dev/null || true
  wait "$sender_pid" 2>/dev/null || true
  sender_pid=
}
has_known_imu() { [ -f "$1" ] && grep -c '"imu_age_ms":[0-9]' "$1" >/dev/null; }
run=("$host" run --config "$source_dir/config/ontology.yaml"
  --source "$source_dir/tests/data/sample/video.avi" --plugin-path "$plugins" --realtime)

# 1. --imu over MQTT: samples for about 3 s, then silence.
start_broker
"${run[@]}" --imu "mqtt://127.0.0.1:$port/robot/imu" --log-level info \
  --out "$work/imu.jsonl" --summary "$work/imu.summary.json" 2>"$work/imu.err" &
run_pid=$!
wait_for_line "$work/imu.err" "robot/imu: subscribed"
publish_imu robot/imu 60
wait "$sender_pid" || fail "mosquitto_pub failed"
sender_pid=
status=0
wait "$run_pid" || status=$?
run_pid=
[ "$status" -eq 0 ] || fail "the run with a live --imu exited $status: $(cat "$work/imu.err")"
stop_broker
[ "$(grep -c "robot/imu: silent" "$work/imu.err")" -eq 1 ] ||
  fail "the silent IMU was not warned about exactly once: $(grep robot/imu "$work/imu.err")"
[ "$(grep -c "robot/imu: dropped a malformed sample" "$work/imu.err")" -eq 1 ] ||
  fail "three malformed samples within 5 s were not warned about in one line: $(grep robot/imu "$work/imu.err")"
python3 - "$work/imu.jsonl" "$work/imu.summary.json" 0.5 imu <<'PY'
import json, statistics, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
summary = json.load(open(sys.argv[2]))
timeout_ms, which = float(sys.argv[3]) * 1e3, sys.argv[4]
key = which + "_age_ms"
ages = [line["inputs"][key] for line in lines]
known = [i for i, age in enumerate(ages) if age is not None]
assert len(known) >= 15, f"only {len(known)} of {len(lines)} frames had a fresh {which} sample"
assert all(0 <= ages[i] <= timeout_ms for i in known), [ages[i] for i in known]
median = statistics.median(ages[i] for i in known)
assert median < 250, f"the median age while samples flowed is {median:.1f} ms (every 50 ms sent)"
after = lines[known[-1] + 1:]
assert len(after) >= 20, f"only {len(after)} frames after the samples stopped"
assert all(line["inputs"][key] is None for line in after)
if which == "imu":
    fd = "floor_detection"
    assert any(lines[i]["agents"][fd]["confidence"] > 0 for i in known), \
        "floor_detection never had a confidence while the orientation was known"
    # (it is still tried now and then, as any agent at confidence 0 is)
    went_on = [(line["frame"], line["agents"][fd]) for line in after
               if line["agents"][fd]["confidence"] != 0]
    assert not went_on, f"floor_detection went on after the orientation went unknown: {went_on[:3]}"
account = summary["inputs"][which]
unknown = sum(age is None for age in ages)
assert account["unknown_frames"] == unknown, (account, unknown)
print(f"{which}: {len(known)} frames known (age median {median:.1f} ms, max "
      f"{max(ages[i] for i in known):.1f} ms), {len(after)} unknown after the silence; summary {account}")
PY
python3 -c '
import json, sys
a = json.load(open(sys.argv[1]))["inputs"]["imu"]
assert 30 <= a["received"] <= 60 and a["malformed"] == 3, a' "$work/imu.summary.json" ||
  fail "the summary's IMU counts: $(cat "$work/imu.summary.json")"

# 2. --odometry over UDP with --input-timeout 0.3: exact counts.
udp_port=$(free_port udp)
"${run[@]}" --odometry "udp://127.0.0.1:$udp_port" --input-timeout 0.3 \
  --out "$work/odo.jsonl" --summary "$work/odo.summary.json" 2>"$work/odo.err" &
run_pid=$!
wait_for_lines "$work/odo.jsonl" 1  # listening before the first frame
python3 - "$udp_port" <<'PY'
import json, socket, sys, time
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
for i in range(40):
    s.sendto(json.dumps({"t": i * 0.05, "speed_mps": 0.8}).encode(), ("127.0.0.1", int(sys.argv[1])))
    if i == 5:
        for bad in [b"{}", b'{"t": 1.0, "speed_mps": "fast"}']:
            s.sendto(bad, ("127.0.0.1", int(sys.argv[1])))
        # A packet delivered late: sent before the sample just taken.
        s.sendto(json.dumps({"t": 0.2, "speed_mps": 9.0}).encode(), ("127.0.0.1", int(sys.argv[1])))
    time.sleep(0.05)
PY
status=0
wait "$run_pid" || status=$?
run_pid=
[ "$status" -eq 0 ] || fail "the run with a live --odometry exited $status: $(cat "$work/odo.err")"
python3 - "$work/odo.jsonl" "$work/odo.summary.json" 0.3 odometry <<'PY'
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
ages = [line["inputs"]["odometry_age_ms"] for line in lines]
known = [a for a in ages if a is not None]
assert len(known) >= 15 and max(known) <= 300, known
assert all(a is None for a in ages[-20:]), ages[-20:]
assert all("imu_age_ms" not in line["inputs"] for line in lines), "an IMU age without a live --imu"
account = json.load(open(sys.argv[2]))["inputs"]["odometry"]
assert account["received"] == 40 and account["malformed"] == 2, account
assert account["out_of_order"] == 1, account
assert account["unknown_frames"] == ages.count(None), (account, ages.count(None))
assert account["address"].startswith("udp://127.0.0.1:"), account
print(f"odometry: {len(known)} frames known (max age {max(known):.1f} ms), summary {account}")
PY
[ "$(grep -c "udp://127.0.0.1:$udp_port: silent" "$work/odo.err")" -eq 1 ] ||
  fail "the silent odometry was not warned about exactly once: $(cat "$work/odo.err")"

# 3. No broker at the start; started, killed mid-run, restarted.
"${run[@]}" --imu "mqtt://127.0.0.1:$port/away/imu" \
  --out "$work/away.jsonl" --summary "$work/away.summary.json" 2>"$work/away.err" &
run_pid=$!
wait_for_lines "$work/away.jsonl" 10
start_broker
publish_imu away/imu 0
wait_until "the IMU was never known after the broker came" has_known_imu "$work/away.jsonl"
stop_sender
stop_broker
lost_at=$(wc -l <"$work/away.jsonl")
wait_for_lines "$work/away.jsonl" $((lost_at + 15))
start_broker
publish_imu away/imu 0
status=0
wait "$run_pid" || status=$?
run_pid=
stop_sender
stop_broker
[ "$status" -eq 0 ] || fail "the run with the broker away exited $status: $(cat "$work/away.err")"
for warning in "cannot reach the MQTT broker" "lost the connection" "subscribed again"; do
  grep -c "away/imu: $warning" "$work/away.err" >/dev/null || fail "no '$warning': $(cat "$work/away.err")"
done
python3 - "$work/away.jsonl" <<'PY'
import itertools, json, sys
ages = [json.loads(l)["inputs"]["imu_age_ms"] for l in open(sys.argv[1])]
states = [known for known, _ in itertools.groupby(a is not None for a in ages)]
assert len(ages) >= 100, f"{len(ages)} frames"
assert states[0] is False and states.count(True) >= 2, \
    f"known/unknown runs {states}: expected unknown first, then known at least twice"
print(f"away: {len(ages)} frames, known/unknown runs {states}")
PY

# 4. Malformed addresses: exit 2 naming the flag; a UDP port in use: exit 2 (bad input).
for args in "--imu mqtt://127.0.0.1:$port" "--imu mqtt://127.0.0.1:99999/x" "--odometry udp://127.0.0.1:0" \
  "--odometry udp://127.0.0.1" "--odometry udp://:9000" "--odometry mqtt://127.0.0.1:$port/a/#"; do
  status=0
  # shellcheck disable=SC2086 # the flag and its value
  "${run[@]}" $args --out "$work/bad.jsonl" 2>"$work/bad.err" || status=$?
  flag=${args%% *}
  [ "$status" -eq 2 ] || fail "$args exited $status, expected 2: $(cat "$work/bad.err")"
  grep -c -- "$flag '.*expected mqtt://HOST\[:PORT\]/TOPIC or udp://\[HOST:\]PORT" "$work/bad.err" >/dev/null ||
    fail "the error for $args does not name the flag and the forms: $(cat "$work/bad.err")"
done
python3 - "$udp_port" "${run[@]}" --odometry "udp://127.0.0.1:$udp_port" --out "$work/busy.jsonl" <<'PY' ||
import socket, subprocess, sys
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.bind(("127.0.0.1", int(sys.argv[1])))
done = subprocess.run(sys.argv[2:], capture_output=True, text=True)
assert done.returncode == 2, (done.returncode, done.stderr)
assert "--odometry" in done.stderr and "cannot listen" in done.stderr, done.stderr
PY
  fail "a UDP port in use"
echo "live inputs: MQTT and UDP samples used while fresh, unknown after the timeout, counted; a broker away and back survived; bad addresses refused"
