#!/usr/bin/env bash
# `monocle run --publish` against a real broker: a mosquitto this script
# starts on a free loopback port and stops, subscribed to with mosquitto_sub.
#   1. every decision of the bundled sample arrives at QoS 1, in frame order,
#      byte for byte the JSONL line of its frame; the agents' reports and the
#      messages arrive too; the retained status says "stopped" afterwards;
#      monocle killed mid-run leaves the last will, {"state":"lost"}, retained;
#   2. a broker killed mid-run (--realtime, so the run lasts 10 s) does not
#      stop the run, which ends with exit 0; restarted on the same port, it is
#      reconnected to, decisions after the restart arrive, and the summary
#      counts the messages dropped meanwhile (a queue of 20);
#   3. a broker that is not there at all: the run goes on, warned about once;
#   4. a malformed --publish URL fails with exit 2 naming the flag.
#   mqtt_publish.sh <source dir> <monocle binary> <plugin folder>
set -euo pipefail
source_dir=$1 host=$2 plugins=$3
work=$(mktemp -d)
broker_pid=
run_pid=
subscriber_pid=
cleanup() {
  for pid in $run_pid $subscriber_pid $broker_pid; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}
# A free loopback port, a mosquitto on it, waiting helpers (needs work, fail).
# shellcheck source=tests/mosquitto_broker.sh
source "$(dirname "$0")/mosquitto_broker.sh"

# Subscribes to PREFIX/# at QoS 1 into FILE and returns once the broker
# has the subscription (a retained marker published first has arrived).
subscribe() {
  local prefix=$1 file=$2
  mosquitto_pub -h 127.0.0.1 -p "$port" -q 1 -r -t "$prefix/ready" -m ready
  mosquitto_sub -h 127.0.0.1 -p "$port" -q 1 -v -t "$prefix/#" >"$file" &
  subscriber_pid=$!
  wait_for_line "$file" "^$prefix/ready ready"
}
stop_subscriber() {
  kill "$subscriber_pid"
  wait "$subscriber_pid" 2>/dev/null || true
  subscriber_pid=
}
run=("$host" run --config "$source_dir/config/ontology.yaml"
  --source "$source_dir/tests/data/sample/video.avi" --imu "$source_dir/tests/data/sample/imu.csv"
  --plugin-path "$plugins")

# 1. The whole sample, every decision in order, equal to its line.
start_broker
subscribe whole "$work/whole.txt"
"${run[@]}" --publish "mqtt://127.0.0.1:$port/whole" --publish-qos 1 \
  --out "$work/whole.jsonl" --summary "$work/whole.summary.json" 2>"$work/whole.err" ||
  fail "the run with a broker exited $?: $(cat "$work/whole.err")"
wait_for_line "$work/whole.txt" '^whole/status {.*"state":"stopped"'
stop_subscriber
python3 - "$work/whole.txt" "$work/whole.jsonl" "$work/whole.summary.json" <<'PY'
import json, sys
received = [line.rstrip("\n").split(" ", 1) for line in open(sys.argv[1])]
lines = [line.rstrip("\n") for line in open(sys.argv[2])]
summary = json.load(open(sys.argv[3]))
decisions = [payload for topic, payload in received if topic == "whole/decision"]
assert len(lines) == 150, f"{len(lines)} decision lines, expected the sample's 150"
frames = [json.loads(d)["frame"] for d in decisions]
assert frames == list(range(150)), f"decisions arrived for frames {frames[:5]}...{frames[-5:]} ({len(frames)})"
assert decisions == lines, "a published decision differs from the JSONL line of its frame"
agents = {t for t, _ in received if t.startswith("whole/agents/")}
assert agents == {"whole/agents/" + a for a in json.loads(lines[0])["agents"]}, agents
for topic, payload in received:
    if topic.startswith("whole/agents/"):
        report = json.loads(payload)
        line = json.loads(lines[report["frame"]])
        expected = dict(line["agents"][topic.split("/")[-1]], frame=line["frame"], t=line["t"])
        assert report == expected, f"{topic} of frame {report['frame']} is not its line's report"
messages = [json.loads(p) for t, p in received if t == "whole/messages"]
assert any(m["concept"] == "decision" for m in messages), "no decision message on whole/messages"
assert messages[-1]["frame"] == 149, "the last frame's messages did not arrive"
states = [json.loads(p)["state"] for t, p in received if t == "whole/status"]
assert states == ["running", "stopped"], states
publish = summary["publish"]
assert publish["target"].endswith("/whole") and publish["dropped"] == 0, publish
assert publish["sent"] == publish["queued"] == 150 * 4 + len(messages), publish
print(f"whole: 150 decisions in order equal to their lines, {publish['sent']} messages sent")
PY
retained=$(mosquitto_sub -h 127.0.0.1 -p "$port" -C 1 -W 5 -t whole/status)
python3 -c 'import json, sys; s = json.loads(sys.argv[1]); assert s["state"] == "stopped" and s["config_digest"].startswith("fnv1a64:"), s' "$retained" ||
  fail "the retained status after the run is $retained"

# 1b. monocle killed mid-run: the broker publishes its last will, retained.
"${run[@]}" --realtime --publish "mqtt://127.0.0.1:$port/will" --out "$work/will.jsonl" 2>/dev/null &
run_pid=$!
wait_for_lines "$work/will.jsonl" 10
kill -9 "$run_pid"
wait "$run_pid" 2>/dev/null || true
run_pid=
retained=$(mosquitto_sub -h 127.0.0.1 -p "$port" -C 1 -W 5 -t will/status)
[ "$retained" = '{"state":"lost"}' ] || fail "the retained status after monocle was killed is $retained"

# 2. The broker killed mid-run and restarted on the same port.
"${run[@]}" --realtime --publish "mqtt://127.0.0.1:$port/away" --publish-queue 20 \
  --out "$work/away.jsonl" --summary "$work/away.summary.json" 2>"$work/away.err" &
run_pid=$!
wait_for_lines "$work/away.jsonl" 20
stop_broker
# Every message the old broker took had its line written first (the line, then
# the publication), so no decision it may have had in flight is later than this.
killed_after=$(tail -n 1 "$work/away.jsonl" | python3 -c 'import json, sys; print(json.load(sys.stdin)["frame"])')
wait_for_lines "$work/away.jsonl" 50  # 30 frames of about 9 messages each: the queue overflows
restarted_after=$(tail -n 1 "$work/away.jsonl" | python3 -c 'import json, sys; print(json.load(sys.stdin)["frame"])')
start_broker
subscribe away "$work/away.txt"
status=0
wait "$run_pid" || status=$?
run_pid=
[ "$status" -eq 0 ] || fail "the run with the broker killed exited $status: $(cat "$work/away.err")"
wait_for_line "$work/away.txt" '^away/status {.*"state":"stopped"'
stop_subscriber
grep -c "lost the connection" "$work/away.err" >/dev/null || fail "the lost broker was not warned about"
python3 - "$work/away.txt" "$work/away.jsonl" "$work/away.summary.json" "$restarted_after" "$killed_after" <<'PY'
import json, sys
received = [line.rstrip("\n").split(" ", 1) for line in open(sys.argv[1])]
lines = {json.loads(l)["frame"]: l.rstrip("\n") for l in open(sys.argv[2])}
summary = json.load(open(sys.argv[3]))
assert summary["end_reason"] == "end of input", summary["end_reason"]
decisions = [payload for topic, payload in received if topic == "away/decision"]
frames = [json.loads(d)["frame"] for d in decisions]
restarted_after, killed_after = int(sys.argv[4]), int(sys.argv[5])
assert any(frame > restarted_after for frame in frames), f"no decisions after frame {restarted_after}: {frames}"
# At least once (QoS 1) allows a decision in flight when the broker died to
# come again after the restart. The queue keeps the newest 20 messages, at least
# 4 a frame (the decision and 3 agents), so it can still hold frames from 5
# before the restart on; the outage's earlier decisions were dropped.
held_from = restarted_after - 5
stale = [frame for frame in frames if killed_after < frame < held_from]
assert not stale, f"dropped decisions of the outage (frames {killed_after + 1}..{held_from - 1}) arrived: {stale}"
assert frames == sorted(set(frames)), "decisions after the restart are out of order"
for payload in decisions:
    assert payload == lines[json.loads(payload)["frame"]], "a decision differs from its line"
publish = summary["publish"]
assert publish["connections"] >= 2, publish
assert publish["dropped"] > 0, publish
assert publish["sent"] + publish["dropped"] == publish["queued"], publish
print(f"away: run to the end, {len(frames)} decisions after the restart (frames {frames[0]}..{frames[-1]}), "
      f"{publish['dropped']} of {publish['queued']} messages dropped, {publish['connections']} connections")
PY
stop_broker

# 3. No broker at all: the run goes on, warned once, everything counted as dropped.
"${run[@]}" --max-frames 30 --publish "mqtt://127.0.0.1:$port/nobody" \
  --out "$work/nobody.jsonl" --summary "$work/nobody.summary.json" 2>"$work/nobody.err" ||
  fail "the run without a broker exited $?: $(cat "$work/nobody.err")"
[ "$(wc -l <"$work/nobody.jsonl")" -eq 30 ] || fail "the run without a broker did not write its 30 lines"
[ "$(grep -c "cannot reach the MQTT broker" "$work/nobody.err")" -eq 1 ] ||
  fail "an absent broker was not warned about exactly once: $(cat "$work/nobody.err")"
python3 -c 'import json, sys; p = json.load(open(sys.argv[1]))["publish"]; assert p["connections"] == 0 and p["sent"] == 0 and p["dropped"] == p["queued"] > 0, p' \
  "$work/nobody.summary.json" || fail "the summary of the run without a broker"

# 4. A malformed URL: exit 2, the flag and the expected form named.
for url in "http://127.0.0.1:$port/x" "mqtt://127.0.0.1:$port" "mqtt://127.0.0.1:99999/x"; do
  status=0
  "${run[@]}" --publish "$url" --out "$work/bad.jsonl" 2>"$work/bad.err" || status=$?
  [ "$status" -eq 2 ] || fail "--publish $url exited $status, expected 2"
  grep -c -- "--publish '$url'.*mqtt://HOST:PORT/TOPIC_PREFIX" "$work/bad.err" >/dev/null ||
    fail "the error for --publish $url does not name the flag and the form: $(cat "$work/bad.err")"
done
echo "mqtt: decisions published in order and equal to their lines; a killed broker survived and reconnected; an absent one warned once; bad URLs exit 2"
