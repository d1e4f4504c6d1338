# shellcheck shell=bash disable=SC2154 # $work and fail() are the sourcing script's
# Sourced by the tests that start a mosquitto of their own (mqtt_publish.sh,
# live_inputs.sh): a free loopback port in $port, start_broker / stop_broker
# (broker_pid), and helpers that wait for a file to fill. The sourcing script
# defines $work (its temporary folder) and fail().
for tool in mosquitto mosquitto_sub mosquitto_pub; do
  command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] ||
    fail "$tool is needed (Debian: mosquitto, mosquitto-clients; see tools/install-deps.sh)"
done
mosquitto=$(command -v mosquitto || echo /usr/sbin/mosquitto)

port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
printf 'listener %s 127.0.0.1\nallow_anonymous true\npersistence false\n' "$port" >"$work/mosquitto.conf"

# Runs the command until it succeeds, every 0.1 s, at most 30 s; else fails saying WHAT.
wait_until() {
  local what=$1
  shift
  for _ in $(seq 300); do
    "$@" && return 0
    sleep 0.1
  done
  fail "$what"
}
has_line() { [ -f "$1" ] && grep -c -- "$2" "$1" >/dev/null; }
has_lines() { [ -f "$1" ] && [ "$(wc -l <"$1")" -ge "$2" ]; }
# Waits until FILE holds a line matching PATTERN.
wait_for_line() { wait_until "no line matching '$2' in $1" has_line "$1" "$2"; }
# Waits until FILE has at least N lines.
wait_for_lines() { wait_until "$1 did not reach $2 lines" has_lines "$1" "$2"; }
broker_answers() { mosquitto_pub -h 127.0.0.1 -p "$port" -t probe -m up 2>/dev/null; }
start_broker() {
  "$mosquitto" -c "$work/mosquitto.conf" >>"$work/mosquitto.log" 2>&1 &
  broker_pid=$!
  wait_until "mosquitto did not come up on port $port" broker_answers
}
stop_broker() {
  kill -9 "$broker_pid"
  wait "$broker_pid" 2>/dev/null || true
  broker_pid=
}
