#!/usr/bin/env bash
# Memory of each node over a real-time run (docs/dds.md, Health). Bounded in time, loopback only
# unless you pass a configuration, stops what it starts (the launcher, by its pid).
#
#   bash bench/memory_soak.sh [BUILD_DIR] [MINUTES] [DDS_CONFIG | small-buffers]
#   (default: build, 10 minutes, the built-in loopback configuration; small-buffers: the built-in
#   one with 128 KiB receive buffers in 32 KiB chunks instead of Cyclone's 1 MiB in 128 KiB)
#
# Runs the paper's station keeping in real time at its 10 Hz for MINUTES, --no-record, and
# every 30 s reads each node's resident memory from /proc: anonymous (RssAnon: heap, stacks,
# Cyclone's receive buffers) and file-backed (RssFile: code and libraries). At the end, per
# node: the first, lowest, highest and last RssAnon, and its growth in kB per hour from the
# highest of the run's first half to the highest of its second. With Cyclone's default 1 MiB
# receive buffers RssAnon is a sawtooth about 1 MB high and 9-12 minutes long (each buffer's pages are touched as data arrives, and
# the buffer is returned when the next is in use), so a run shorter than half an hour shows
# the rising edge; with small-buffers (or Sizing/ReceiveBufferSize in a DDS_CONFIG of your own,
# which must name its interface) it levels off within five minutes: what still grows then grows.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$top/build}
minutes=${2:-10}
config=${3:-}
bin=$build/bin
work=$(mktemp -d)
launcher=
stop_launcher() { [ -n "$launcher" ] && kill "$launcher" 2>/dev/null && wait "$launcher" 2>/dev/null; rm -rf "$work"; }
trap stop_launcher EXIT

case "$minutes" in '' | *[!0-9]*) echo "memory_soak: MINUTES must be a whole number, not '$minutes'" >&2; exit 2 ;; esac
[ "$minutes" -ge 1 ] || { echo "memory_soak: MINUTES must be at least 1" >&2; exit 2; }
if [ "$config" = small-buffers ]; then
  config=$work/loopback-small-buffers.xml
  sed 's|^    <Internal>|    <Sizing>\n      <ReceiveBufferSize>128KiB</ReceiveBufferSize>\n      <ReceiveBufferChunkSize>32KiB</ReceiveBufferChunkSize>\n    </Sizing>\n    <Internal>|' \
    "$top/idl/cyclonedds-loopback.xml" > "$config"
  grep -q "<ReceiveBufferSize>" "$config" || { echo "memory_soak: no <Internal> in idl/cyclonedds-loopback.xml to put Sizing before" >&2; exit 1; }
fi
[ -z "$config" ] || [ -r "$config" ] || { echo "memory_soak: cannot read the DDS configuration $config" >&2; exit 2; }

# The station keeping scenario, its duration set to the soak's.
scenario=$work/soak.yaml
sed -E "s/^(  duration_s:) *[0-9.eE+]+.*/\1 $((minutes * 60))/" "$top/scenarios/station_keeping.yaml" > "$scenario"
grep -q "^  duration_s: $((minutes * 60))$" "$scenario" || { echo "memory_soak: no duration_s line to set in station_keeping.yaml" >&2; exit 1; }

args=(launch "$scenario" --mode realtime --no-record --out "$work/out")
[ -n "$config" ] && args+=(--dds-config "$config")
"$bin/tecs" "${args[@]}" > "$work/launch.log" 2>&1 &
launcher=$!

# The nodes' pids, from launch.json (written once every node has started).
for _ in $(seq 1 300); do
  [ -s "$work/out/launch.json" ] && grep -q '"pid"' "$work/out/launch.json" && break
  kill -0 "$launcher" 2>/dev/null || { cat "$work/launch.log" >&2; exit 1; }
  sleep 0.1
done
mapfile -t nodes < <(awk '/"(plant|reel-controller|crawler)": \{/ {gsub(/[":{ ]/, "", $1); name = $1} /"pid":/ {gsub(/[ ,]/, "", $2); print name "=" $2}' "$work/out/launch.json")
[ "${#nodes[@]}" -eq 3 ] || { echo "memory_soak: expected 3 nodes in launch.json, found ${#nodes[@]}" >&2; exit 1; }

echo "== memory of each node, real time at 10 Hz for $minutes min${config:+, DDS config $config}: RssAnon / RssFile [kB] every 30 s"
printf "%8s" "t [s]"; for n in "${nodes[@]}"; do printf "  %22s" "${n%%=*}"; done; echo
samples=$work/samples
t=0
while kill -0 "$launcher" 2>/dev/null; do
  line=$(printf "%8d" "$t")
  for n in "${nodes[@]}"; do
    pid=${n##*=}
    anon=$(awk '/^RssAnon:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
    file=$(awk '/^RssFile:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
    [ -n "$anon" ] || continue 2  # the node has ended: the run is over
    line+=$(printf "  %10s / %9s" "$anon" "$file")
    echo "$t ${n%%=*} $anon" >> "$samples"
  done
  echo "$line"
  sleep 30
  t=$((t + 30))
done
wait "$launcher" && status=0 || status=$?
launcher=
tail -n 1 "$work/launch.log"
[ "$status" -eq 0 ] || { echo "memory_soak: the launch failed (status $status)" >&2; cat "$work/launch.log" >&2; exit 1; }

# The growth is read from peak to peak, the highest RssAnon of the second half against that
# of the first, so that the receive buffers' sawtooth does not pass for growth or for a fall.
echo "== RssAnon per node [kB]: first, lowest, highest, last; growth, highest of the second half against the first [kB per hour]"
awk -v half=$((minutes * 30)) '
  { key = $2; t = $1; v = $3
    if (!(key in first)) { first[key] = v; lo[key] = v; hi[key] = v; order[++n] = key }
    if (v < lo[key]) lo[key] = v
    if (v > hi[key]) hi[key] = v
    last[key] = v
    if (t < half) { if (!(key in hi1) || v > hi1[key]) hi1[key] = v }
    else if (!(key in hi2) || v > hi2[key]) hi2[key] = v }
  END {
    for (i = 1; i <= n; ++i) {
      k = order[i]
      rate = (k in hi1 && k in hi2) ? sprintf("%+.0f", (hi2[k] - hi1[k]) * 3600 / half) : "n/a"
      printf "%-16s %8d %8d %8d %8d   %s\n", k, first[k], lo[k], hi[k], last[k], rate
    } }' "$samples"
