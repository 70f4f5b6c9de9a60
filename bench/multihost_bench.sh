#!/usr/bin/env bash
# Multi-host benchmark (issue: the stack across hosts). Root: it makes network namespaces,
# its own and the launcher's, and deletes them; nothing leaves this machine.
#  1. the paper's 20-orbit station keeping (1,123,000 ticks) in lockstep, --no-record: on one
#     host, across three (scenarios/hosts/three_hosts.yaml), and across three with 5 % of the
#     reel controller's incoming datagrams dropped; wall time and the cost of a tick;
#  2. a ddsperf ping-pong (listener mode) between two such hosts, with the host configuration
#     `tecs config` writes, and on loopback, for the ratio of a tick to a round trip.
#   bash bench/multihost_bench.sh [BUILD_DIR] [ORBITS]   (defaults: build 20; ~10 minutes)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$top/build}/bin
orbits=${2:-20}
work=$(mktemp -d)
tag=bench$$
cleanup() {
  for ns in "$tag-a" "$tag-b" "$tag-sw"; do ip netns del "$ns" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
sed "s/^\(  duration_s:\) [0-9.]*/\1 $(( orbits * 5615 ))/" "$top/scenarios/station_keeping.yaml" > "$work/sk.yaml"
sed 's/nodes: \[reel-controller\]/nodes: [reel-controller]\n    drop_percent: 5/' "$top/scenarios/hosts/three_hosts.yaml" > "$work/lossy.yaml"

run() {  # NAME ARGS... -> a result line
  local name=$1; shift
  "$bin/tecs" launch "$work/sk.yaml" --no-record --out "$work/$name" "$@" > "$work/$name.log" 2>&1 || { tail -5 "$work/$name.log"; exit 1; }
  python3 - "$name" "$work/$name" <<'PY'
import json, os, sys
name, out = sys.argv[1], sys.argv[2]
r = json.load(open(os.path.join(out, "rate_group.json")))
line = "%-14s %7.1f s wall, %6.1f us a tick" % (name, r["wall_time_s"], 1e6 / r["ticks_per_wall_second"])
launch = json.load(open(os.path.join(out, "launch.json")))
dropped = sum(h.get("dropped_datagrams", 0) for h in launch.get("hosts", {}).values())
resent = sum(g.get("retransmitted_bytes", 0) for g in r.get("nodes", {}).values())
if launch.get("hosts"):
    line += ", %d datagrams dropped, %.1f MB resent" % (dropped, resent / 1e6)
print(line, flush=True)
PY
}

echo "== 1. $orbits orbits in lockstep ($(date -u +%H:%M) UTC, load $(cut -d' ' -f1-3 /proc/loadavg))"
run one-host
run three-hosts --hosts "$top/scenarios/hosts/three_hosts.yaml"
run three-lossy-5 --hosts "$work/lossy.yaml"
cmp -s "$work/one-host/timeseries.csv" "$work/three-hosts/timeseries.csv" && echo "three hosts: bit-identical to one host" || echo "three hosts: DIFFERENT"
cmp -s "$work/one-host/timeseries.csv" "$work/three-lossy-5/timeseries.csv" && echo "5 % loss: bit-identical to one host" || echo "5 % loss: DIFFERENT"

echo "== 2. ddsperf ping-pong (listener mode, 10 s), between two hosts and on loopback"
ip netns add "$tag-sw"; ip -n "$tag-sw" link add br0 type bridge; ip -n "$tag-sw" link set br0 up
i=0
for h in a b; do
  i=$((i + 1))
  ip netns add "$tag-$h"
  ip -n "$tag-sw" link add "p$i" type veth peer name tecs0 netns "$tag-$h"
  ip -n "$tag-sw" link set "p$i" master br0 up
  ip -n "$tag-$h" addr add "10.78.0.$i/24" dev tecs0
  ip -n "$tag-$h" link set tecs0 up
  ip -n "$tag-$h" link set lo up
  "$bin/tecs" config --host "10.78.0.$i" --peers 10.78.0.1 10.78.0.2 --out "$work/$h.xml"
done
rtt() {  # PONG_PREFIX PING_PREFIX CONFIG_A CONFIG_B -> median round trip [us] (twice ddsperf's figure)
  CYCLONEDDS_URI="file://$3" timeout 20 $1 ddsperf -D 12 pong listener > "$work/pong.log" 2>&1 &
  local pong=$!
  sleep 1
  CYCLONEDDS_URI="file://$4" timeout 20 $2 ddsperf -D 10 ping listener > "$work/ping.log" 2>&1 || true
  kill "$pong" 2>/dev/null || true; wait "$pong" 2>/dev/null || true
  grep "size 12" "$work/ping.log" | tail -n +2 | sed -E 's/.* 50% ([0-9.]+)us.*/\1/' | sort -n | awk '{v[NR]=$1} END {if (NR == 0) {print "none"; exit} print 2 * ((NR % 2) ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2)}'
}
between=$(rtt "ip netns exec $tag-a" "ip netns exec $tag-b" "$work/a.xml" "$work/b.xml")
loop=$(rtt "" "" "$top/idl/cyclonedds-loopback.xml" "$top/idl/cyclonedds-loopback.xml")
echo "round trip between two hosts: $between us; on loopback: $loop us"
python3 - "$work" "$between" "$loop" <<'PY'
import json, os, sys
work, between, loop = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
for name, rtt in (("one-host", loop), ("three-hosts", between), ("three-lossy-5", between)):
    r = json.load(open(os.path.join(work, name, "rate_group.json")))
    us = 1e6 / r["ticks_per_wall_second"]
    print("%-14s %.1f us a tick = %.2f x its round trip (%.1f us)" % (name, us, us / rtt, rtt))
PY
