#!/usr/bin/env bash
# DDS Security benchmark (issue: DDS Security). Loopback only, bounded, stops what it starts;
# the keystore is made for the bench in a temporary folder and removed with it.
#  1. the paper's 20-orbit station keeping (1,123,000 ticks) through the stack in lockstep,
#     --pin --no-record, without and with --secure, alternated, PAIRS times: wall time and the
#     cost of a tick (median, fastest and slowest whole second), and the ratio of each pair;
#  2. real time at 100 Hz for RT_SECONDS, without and with --secure: the plant's median, p99 and
#     maximum period error, late commands and overruns; every node's period error and held
#     commands.
# Medians at the end. The host is shared: runs drift with its load (read the pairs, not one run).
#   bash bench/security_bench.sh [BUILD_DIR] [PAIRS] [RT_SECONDS]
#   (defaults: build 2 60; about 12 minutes on the 2-core build machine)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$top/build}/bin
pairs=${2:-2}
rt_seconds=${3:-60}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scenario=${TECS_BENCH_SCENARIO:-$top/scenarios/station_keeping.yaml}  # another, only to try the bench out
domain=$(( ($$ % 200) + 20 ))
config="file://$top/idl/cyclonedds-loopback.xml"
# launch, realtime: bench/stack_bench_lib.sh.
. "$top/bench/stack_bench_lib.sh"
"$bin/tecs" security init "$work/keys" > /dev/null 2>&1

echo "== 1. $(basename "$scenario"), lockstep, --pin --no-record, without and with --secure, $pairs pairs ($(date -u +%H:%M) UTC, load $(cut -d' ' -f1-3 /proc/loadavg))"
: > "$work/pairs.txt"
for i in $(seq 1 "$pairs"); do
  plain=$(launch "plain-$i" --pin --no-record)
  secure=$(launch "secure-$i" --pin --no-record --secure "$work/keys")
  cmp -s "$work/plain-$i/timeseries.csv" "$work/secure-$i/timeseries.csv" && same=bit-identical || same=DIFFERENT
  python3 - "$i" "$same" $plain $secure "$work/pairs.txt" <<'PY'
import sys
i, same = sys.argv[1], sys.argv[2]
p = list(map(float, sys.argv[3:8])); s = list(map(float, sys.argv[8:13]))
for name, r in (("insecure", p), ("secure", s)):
    print("pair %s %-8s: %7.1f s wall, %5.1f us per tick (median second %.1f us, fastest %.1f, slowest %.1f)" % (i, name, r[0], r[1], r[2], r[3], r[4]))
print("pair %s: secure / insecure %.2f x wall, +%.1f us a tick; telemetry %s" % (i, s[0] / p[0], s[1] - p[1], same))
open(sys.argv[13], "a").write("%f %f %f %f\n" % (p[0], s[0], p[1], s[1]))
PY
done
python3 - "$work/pairs.txt" <<'PY'
import statistics, sys
rows = [tuple(map(float, l.split())) for l in open(sys.argv[1]) if l.strip()]
ratio = [s / p for p, s, _, _ in rows]
print("median of %d pairs: insecure %.1f s (%.1f us a tick), secure %.1f s (%.1f us a tick); ratio %.2f (%.2f-%.2f)"
      % (len(rows), statistics.median(r[0] for r in rows), statistics.median(r[2] for r in rows), statistics.median(r[1] for r in rows),
         statistics.median(r[3] for r in rows), statistics.median(ratio), min(ratio), max(ratio)))
PY

echo "== 2. real time, 100 Hz, $rt_seconds s, without and with --secure ($(date -u +%H:%M) UTC)"
sed -e "s/^  duration_s: .*/  duration_s: $rt_seconds/" -e 's/control_rate_Hz: 10 /control_rate_Hz: 100 /' \
    -e 's/step_s: 0.1 /step_s: 0.01 /' -e 's/output_interval_s: 10 /output_interval_s: 1 /' \
    "$top/scenarios/station_keeping.yaml" > "$work/rt.yaml"
realtime rt-insecure "$work/rt.yaml"
realtime rt-secure "$work/rt.yaml" --secure "$work/keys"
