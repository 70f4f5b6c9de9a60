#!/usr/bin/env bash
# The newcomer's path, kept true: every command of README.md's "Using tecs" table run as the
# README writes it, on a short crawl (300 s, the crawl from 100 s), in a network namespace of
# its own (its loopback only: no DDS packet leaves it, whatever runs beside it), each exit
# status checked against the README's table and each file the command names checked.
#   bash scripts/walkthrough.sh        (after scripts/build.sh; root, or unprivileged user namespaces)
# Prints one line per step; exits 1 naming the first step that did not do what the README says.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
if [ "${TECS_WALKTHROUGH_NETNS:-}" != 1 ]; then
  if [ "$(id -u)" = 0 ]; then
    exec unshare --net env TECS_WALKTHROUGH_NETNS=1 bash "$0" "$@"
  fi
  exec unshare --map-root-user --net env TECS_WALKTHROUGH_NETNS=1 bash "$0" "$@"
fi
ip link set lo up
bin=$top/build/bin
tecs=$bin/tecs
work=$(mktemp -d /tmp/tecs-walkthrough.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
cd "$work"
start=$(date +%s)
steps=0

fail() {
  echo "walkthrough: FAILED: $*" >&2
  for f in "$work"/*.log; do
    echo "--- $f" >&2
    tail -n 20 "$f" >&2
  done
  exit 1
}
# step NAME STATUS COMMAND...: runs it (output to NAME.log), checks the exit status.
step() {
  local name=$1 want=$2 got=0
  shift 2
  timeout -k 30 300 "$@" > "$name.log" 2>&1 || got=$?
  [ "$got" = "$want" ] || fail "$name: exit status $got, the README says $want: $*"
  steps=$((steps + 1))
  echo "walkthrough: $name: exit $got as the README says"
}
# files NAME PATH...: each path exists.
files() {
  local name=$1
  shift
  for f in "$@"; do [ -e "$f" ] || fail "$name: $f was not written"; done
}
# says NAME TEXT: the step's output says it.
says() { grep -qF -- "$2" "$1.log" || fail "$1: its output does not say '$2'"; }
# background NAME COMMAND...: started now, waited for by wait_for.
background() {
  local name=$1
  shift
  "$@" > "$name.log" 2>&1 &
  pids+=($!)
  eval "pid_$name=$!"
}
wait_for() {  # NAME STATUS
  local name=$1 want=$2 got=0 pid_var="pid_$1"
  wait "${!pid_var}" || got=$?
  [ "$got" = "$want" ] || fail "$name: exit status $got, the README says $want"
  steps=$((steps + 1))
  echo "walkthrough: $name: exit $got as the README says"
}

sed -e 's/^\(  duration_s:\).*/\1 300/' -e 's/^\(  start_s:\).*/\1 100/' "$top/scenarios/crawl_1km_to_5km.yaml" > crawl.yaml
sed -e 's/^\(  duration_s:\).*/\1 20/' -e 's/^\(  start_s:\).*/\1 5/' "$top/scenarios/crawl_1km_to_5km.yaml" > paced.yaml
run=(--domain 7 --partition walkthrough)

# tecs sim, tecs run (with a swap), tecs analyze
step sim 0 "$tecs" sim crawl.yaml --out out/sim
files sim out/sim/timeseries.csv out/sim/summary.json
step run 0 "$tecs" run crawl.yaml --out out/run --controller paper --swap 1500:passive
files run out/run/timeseries.csv out/run/summary.json
grep -q '"handovers"' out/run/summary.json || fail "run: summary.json has no handovers"
step analyze 0 "$tecs" analyze out/run
files analyze out/run/analysis/report.html out/run/analysis/report.md

# tecs launch: recorded, then export, verify (in process and a node), replay
step launch 0 "$tecs" launch crawl.yaml --out out/launch
files launch out/launch/{timeseries.csv,summary.json,rate_group.json,launch.json,logs,recording.mcap,recording.json}
says launch "tecs launch: crawl_1km_to_5km: completed"
step export 0 "$tecs" export out/launch/recording.mcap --csv out/csv
files export out/csv/export.json
step verify 0 "$tecs" verify out/launch/recording.mcap --controller paper
says verify "agree"
step verify-planner 0 "$tecs" verify out/launch/recording.mcap --planner mht
step verify-other 1 "$tecs" verify out/launch/recording.mcap --controller passive
background node "$bin/tecs-reel-controller" crawl.yaml --domain 8 --partition hil
step verify-node 0 "$tecs" verify out/launch/recording.mcap --node reel-controller --domain 8 --partition hil
wait_for node 0
background node "$bin/tecs-reel-controller" crawl.yaml --domain 9 --partition hil
step replay 0 "$tecs" replay out/launch/recording.mcap --domain 9 --partition hil
wait_for node 0
step replay-fast 0 "$tecs" replay out/launch/recording.mcap --domain 10 --partition nobody --mode fast

# --without: the printed command line, run as printed, completes the run
background without "$tecs" launch crawl.yaml --out out/without --without reel-controller "${run[@]}"
for _ in $(seq 100); do grep -q -- "--partition walkthrough" without.log 2> /dev/null && break; sleep 0.1; done
line=$(grep -A1 "without reel-controller: start your own" without.log | tail -n 1)
[ -n "$line" ] || fail "launch --without: no command line on stdout"
step own-node 0 bash -c "$line"
wait_for without 0
files without out/without/summary.json

# A running stack, in real time (20 s): record it, watch it (bridge), swap its controller
background swap "$tecs" swap "${run[@]}" --to passive --at-tick 100 --timeout 120 --scenario paced.yaml --log swapped.log
background record "$tecs" record "${run[@]}" --out out/recorded.mcap
background bridge "$tecs" bridge "${run[@]}" --port 18765
step launch-paced 0 "$tecs" launch paced.yaml --mode realtime --out out/paced --no-record "${run[@]}"  # tecs record records it
wait_for swap 0
wait_for record 0
wait_for bridge 0
files record out/recorded.mcap out/recorded.json
grep -q 'reel-controller-passive' out/paced/launch.json || fail "swap: launch.json has no handover to passive"

# The lab's files: a keystore, a host's DDS configuration
step security-init 0 "$tecs" security init ks
files security-init ks/identity_ca.pem ks/permissions_ca.pem
step security-add-node 0 "$tecs" security add-node my-node --keystore ks \
  --allow-publish tecs/ActuatorCommand tecs/NodeStatus --allow-subscribe tecs/SensorFrame tecs/Guidance tecs/RunControl tecs/Scenario
files security-add-node ks/nodes/my-node
step config 0 "$tecs" config --host 127.0.0.1 --peers 127.0.0.1 --out lab.xml
files config lab.xml

# A sweep and its report; a Slurm job array written, collected before it ran
step sweep 0 "$tecs" sweep "$top/scenarios/sweeps/mht_alpha_gamma.yaml" --out out/sweep --jobs 2
files sweep out/sweep/results.csv out/sweep/results.json
step sweep-report 0 "$tecs" sweep report out/sweep
step sweep-slurm 0 "$tecs" sweep "$top/scenarios/sweeps/mht_alpha_gamma.yaml" --slurm out/slurm
files sweep-slurm out/slurm/sweep.sbatch
step sweep-collect 3 "$tecs" sweep collect out/slurm
says sweep-collect "9 missing (cases 0-8)"

# The exit table's 2: bad input refused before anything starts
step bad-controller 2 "$tecs" launch crawl.yaml --swap 500:lqr --out out/bad
[ ! -e out/bad ] || fail "bad-controller: a refused launch wrote out/bad"

echo "walkthrough: $steps steps as the README says, in $(($(date +%s) - start)) s"
