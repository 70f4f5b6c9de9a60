#!/usr/bin/env bash
# Telemetry benchmark (issue: telemetry). Loopback only, bounded, stops what it starts.
#  1. the paper's 20-orbit station keeping (1.12 million ticks) through the stack in lockstep,
#     --pin: unrecorded (--no-record), recorded as `tecs launch` does by default (the plant
#     records), and recorded by a tecs-recorder process (--recorder process), alternated, PAIRS
#     times; wall time of each launch, the plant's ticks per wall second, the recording's
#     messages, bytes and losses;
#  2. the live bridge: ORBITS_LIVE orbits unrecorded, without a bridge and with `--live PORT`
#     and one Foxglove client (tests/bridge/live_client.mjs) reading every tecs/SensorFrame,
#     alternated, PAIRS times: the plant's ticks per wall second.
# Medians at the end. The host is shared: runs drift with its load (read the pairs, not one run).
#   bash bench/telemetry_bench.sh [BUILD_DIR] [PAIRS] [ORBITS] [ORBITS_LIVE]
#   (defaults: build 2 20 2; ~30 minutes on the 2-core build machine; ORBITS 0: part 2 only)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$top/build}
pairs=${2:-2}
orbits=${3:-20}
orbits_live=${4:-2}
tecs=$build/bin/tecs
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

scenario_of() {  # ORBITS -> a copy of the station keeping of that many orbits (5615 s each)
  local s="$work/sk_$1.yaml"
  sed "s/^\(  duration_s:\) [0-9.]*/\1 $(( $1 * 5615 ))/" "$top/scenarios/station_keeping.yaml" > "$s"
  echo "$s"
}

one_run() {  # LABEL SCENARIO ARGS... -> a result line
  local label=$1 scenario=$2; shift 2
  local out="$work/run"
  rm -rf "$out"
  local t0 t1
  t0=$(date +%s.%N)
  "$tecs" launch "$scenario" --out "$out" --pin "$@" >/dev/null 2>&1
  t1=$(date +%s.%N)
  python3 - "$label" "$t0" "$t1" "$out" <<'PY'
import json, os, sys
label, t0, t1, out = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
rg = json.load(open(os.path.join(out, "rate_group.json")))
line = f"{label:10s} wall {t1 - t0:8.1f} s  plant {rg['ticks_per_wall_second']:8.0f} ticks/s"
rec = os.path.join(out, "recording.json")
if os.path.exists(rec):
    r = json.load(open(rec))
    line += f"  recording {r['messages']} messages, {r['file_bytes'] / 1e6:.1f} MB, {r['lost']} lost"
print(line, flush=True)
PY
}

: > "$work/recording.txt"
if [ "$orbits" -gt 0 ]; then  # 0: the live part only
sk=$(scenario_of "$orbits")
echo "== 1. $orbits orbits, recorded against unrecorded ($(date -u +%H:%M) UTC, load $(cut -d' ' -f1-3 /proc/loadavg))"
for i in $(seq "$pairs"); do
  one_run unrecorded "$sk" --no-record
  one_run plant "$sk"
  one_run process "$sk" --recorder process
done | tee "$work/recording.txt"
fi

live=$(scenario_of "$orbits_live")
echo "== 2. $orbits_live orbits, with and without the live bridge and one client ($(date -u +%H:%M) UTC, load $(cut -d' ' -f1-3 /proc/loadavg))"
for i in $(seq "$pairs"); do
  one_run no-bridge "$live" --no-record
  port=$(( 20000 + ($$ % 20000) ))
  "$tecs" launch "$live" --out "$work/live" --pin --no-record --live "$port" >/dev/null 2>&1 &
  launch_pid=$!
  until grep -qs "on ws://" "$work/live/logs/bridge.log"; do sleep 0.1; done
  node "$top/tests/bridge/live_client.mjs" "ws://127.0.0.1:$port" tecs/SensorFrame 0 "$work/client.json" tally >/dev/null 2>&1 || true
  wait "$launch_pid"
  python3 - "$work/live" "$work/client.json" <<'PY'
import json, os, sys
rg = json.load(open(os.path.join(sys.argv[1], "rate_group.json")))
c = json.load(open(sys.argv[2]))
print(f"bridge     plant {rg['ticks_per_wall_second']:8.0f} ticks/s  client decoded {c['decoded']} frames", flush=True)
PY
done | tee "$work/live.txt"

echo "== medians"
python3 - "$work/recording.txt" "$work/live.txt" <<'PY'
import re, statistics, sys
for path in sys.argv[1:]:
    by = {}
    for line in open(path):
        m = re.match(r"(\S+)\s.*?plant\s+(\d+) ticks/s", line)
        w = re.search(r"wall\s+([\d.]+) s", line)
        if m: by.setdefault(m.group(1), []).append((float(m.group(2)), float(w.group(1)) if w else None))
    for k, v in by.items():
        t = statistics.median(x for x, _ in v)
        walls = [w for _, w in v if w is not None]
        print(f"{k:10s} median {t:8.0f} ticks/s" + (f", wall {statistics.median(walls):.1f} s" if walls else "") + f"  ({len(v)} runs)")
PY
