#!/usr/bin/env bash
# Stack benchmark (issue: DDS stack). Bounded in time, loopback only, stops what it starts.
#  1. ddsperf ping-pong round trip on a private domain with the project's loopback config, in
#     both of ddsperf's trigger modes: listener (its default; our nodes work in listeners too)
#     and waitset;
#  2. the paper's 20-orbit station keeping at 10 Hz (1.12 million ticks) through the full
#     stack in lockstep: --pin --no-record (the control loop), then as `tecs launch` runs it by
#     default (recorded, the OS placing the nodes): wall time, ticks per second, per-tick cost
#     against the round trips;
#  3. real time at 100 Hz for 60 s: median and 99th-percentile period error, late commands,
#     overruns.
#   bash bench/stack_bench.sh [BUILD_DIR]        (about 8 minutes on the 2-core build machine)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$top/build}
bin=$build/bin
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

export CYCLONEDDS_URI="file://$top/idl/cyclonedds-loopback.xml"
domain=$(( ($$ % 200) + 20 ))
for mode in listener waitset; do
  echo "== ddsperf ping-pong ($mode), 10 s, loopback config"
  timeout 20 ddsperf -i "$domain" -D 12 pong "$mode" > "$work/pong.log" 2>&1 &
  pong=$!
  sleep 1
  timeout 20 ddsperf -i "$domain" -D 10 ping "$mode" > "$work/ping-$mode.log" 2>&1 || true
  kill "$pong" 2>/dev/null || true
  wait "$pong" 2>/dev/null || true
  grep "size 12" "$work/ping-$mode.log" | tail -2
done
unset CYCLONEDDS_URI
# The median round trip of the last 5 one-second reports, in microseconds.
rtt() { grep "size 12" "$work/ping-$1.log" | tail -5 | sed -E 's/.* 50% ([0-9.]+)us.*/\1/' | sort -n | sed -n 3p; }
rtt_listener=$(rtt listener)
rtt_waitset=$(rtt waitset)

lockstep() {  # NAME ARGS...
  local name=$1; shift
  echo "== 20-orbit station keeping through the stack, lockstep, $name"
  "$bin/tecs" launch "$top/scenarios/station_keeping.yaml" --out "$work/$name" "$@" > "$work/$name.log" 2>&1 || { cat "$work/$name.log"; exit 1; }
  python3 - "$work/$name/rate_group.json" "$rtt_listener" "$rtt_waitset" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); rl, rw = float(sys.argv[2]), float(sys.argv[3])
us = 1e6 / r['ticks_per_wall_second']
print('ticks %d in %.1f s wall: %.0f ticks/s, %.1f us per tick = %.2f x the ddsperf round trip (listener %.1f us), %.2f x (waitset %.1f us)'
      % (r['ticks'], r['wall_time_s'], r['ticks_per_wall_second'], us, us / rl, rl, us / rw, rw))
PY
}
lockstep pinned-no-record --pin --no-record
lockstep default-recorded
du -h "$work/default-recorded/recording.mcap" | cut -f1 | sed 's/^/recording: /'

echo "== real time, 100 Hz, 60 s"
sed -e 's/^  duration_s: .*/  duration_s: 60/' -e 's/control_rate_Hz: 10 /control_rate_Hz: 100 /' \
    -e 's/step_s: 0.1 /step_s: 0.01 /' -e 's/output_interval_s: 10 /output_interval_s: 1 /' \
    "$top/scenarios/station_keeping.yaml" > "$work/rt.yaml"
"$bin/tecs" launch "$work/rt.yaml" --mode realtime --out "$work/rt" > "$work/rt.log" 2>&1 || { cat "$work/rt.log"; exit 1; }
python3 -c "import json; r=json.load(open('$work/rt/rate_group.json')); e=r['period_error_ns']; print('ticks %d: period error median %.1f us, p99 %.1f us, max %.1f us; late commands %d, overruns %d' % (r['ticks'], e['median']/1e3, e['p99']/1e3, e['max']/1e3, r['late_commands'], r['overruns']))"
