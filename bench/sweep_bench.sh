#!/usr/bin/env bash
# Sweep benchmark (issue: parametric sweeps). The paper's crawl (scenarios/crawl_1km_to_5km.yaml,
# 150,000 ticks, a sample every 1 s) over a grid of CASES (4 x 4 = 16 by default) of the MHT
# law's alpha and gamma:
#  1. in process, `tecs sweep --jobs 1` and `--jobs 2`, REPS times each into fresh folders:
#     median wall time (min-max), cases per minute, the scaling from 1 to 2 cores;
#  2. as a Slurm job array on a one-node cluster (scripts/slurm_cluster.sh, on loopback, stopped
#     at the end): one case per task and 8 cases per task, from sbatch until the last task has
#     left the queue (squeue polled every 0.1 s); the overhead per task against the in-process
#     run on the same 2 cores: (job wall - in-process wall at --jobs 2) x 2 cores / tasks.
#   bash bench/sweep_bench.sh [BUILD_DIR] [REPS]   (defaults: build 3; ~3 minutes)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
tecs=${1:-$top/build}/bin/tecs
reps=${2:-3}
work=$(mktemp -d /tmp/tecs-sweep-bench.XXXXXX)
cluster=$work/c
cleanup() {
  bash "$top/scripts/slurm_cluster.sh" stop "$cluster" > /dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
cat > "$work/grid.yaml" <<YAML
name: bench_grid
base: $top/scenarios/crawl_1km_to_5km.yaml
axes:
  - key: maneuver.alpha_per_s
    values: [7.0e-4, 1.0e-3, 1.2e-3, 1.4e-3]
  - key: maneuver.gamma
    values: [2, 3, 4, 6]
YAML
cases=16

median_line() {  # LABEL SECONDS... -> median (min-max), cases/min
  python3 - "$cases" "$@" <<'PY'
import statistics, sys
cases, label, times = int(sys.argv[1]), sys.argv[2], [float(t) for t in sys.argv[3:]]
m = statistics.median(times)
print("%-26s %6.2f s median (%.2f-%.2f, %d runs), %5.1f cases/min" % (label, m, min(times), max(times), len(times), 60 * cases / m))
PY
}
now() { date +%s.%N; }

echo "== 1. $cases cases of the paper's crawl in process ($(date -u +%H:%M) UTC, load $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores)"
declare -A wall
for jobs in 1 2; do
  times=()
  for r in $(seq "$reps"); do
    t0=$(now)
    "$tecs" sweep "$work/grid.yaml" --out "$work/local-$jobs-$r" --jobs "$jobs" --quiet > "$work/local.log" 2>&1 || { tail -5 "$work/local.log"; exit 1; }
    times+=("$(python3 -c "print($(now) - $t0)")")
  done
  median_line "--jobs $jobs" "${times[@]}"
  wall[$jobs]=$(IFS=,; python3 -c "import statistics; print(statistics.median([${times[*]}]))")
done
python3 -c "print('scaling 1 -> 2 cores: %.2fx' % (${wall[1]} / ${wall[2]}))"
cmp -s <(python3 -c "import json;[print({k:v for k,v in c.items() if k!='wall_time_s'}) for c in json.load(open('$work/local-1-1/results.json'))['cases']]") \
       <(python3 -c "import json;[print({k:v for k,v in c.items() if k!='wall_time_s'}) for c in json.load(open('$work/local-2-1/results.json'))['cases']]") \
  && echo "rows of --jobs 1 and --jobs 2: identical" || echo "rows of --jobs 1 and --jobs 2: DIFFERENT"

echo "== 2. the same cases as a Slurm job array (one-node cluster, $(nproc) CPUs)"
t0=$(now)
eval "$(bash "$top/scripts/slurm_cluster.sh" start "$cluster" 2> "$work/cluster.log" | tail -n1)"
python3 -c "print('cluster start: %.2f s' % ($(now) - $t0))"
for per_task in 1 8; do
  dir=$work/slurm-$per_task
  "$tecs" sweep "$work/grid.yaml" --slurm "$dir" --cases-per-task "$per_task" > /dev/null 2>&1
  tasks=$(( (cases + per_task - 1) / per_task ))
  t0=$(now)
  job=$(sbatch --parsable "$dir/sweep.sbatch")
  for _ in $(seq 6000); do  # 600 s at most
    [ -z "$(squeue -h -j "$job" -o %i 2>/dev/null)" ] && break
    sleep 0.1
  done
  t=$(python3 -c "print($(now) - $t0)")
  "$tecs" sweep collect "$dir" > "$work/collect.log" 2>&1 || { cat "$work/collect.log"; exit 1; }
  python3 - "$per_task" "$tasks" "$t" "${wall[2]}" <<'PY'
import sys
per, tasks, t, local = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
print("%2d case(s) a task, %2d tasks: %6.2f s from sbatch to done (in process, --jobs 2: %.2f s); overhead %.2f s a task"
      % (per, tasks, t, local, (t - local) * 2 / tasks))
PY
  cmp -s <(python3 -c "import json;[print({k:v for k,v in c.items() if k!='wall_time_s'}) for c in json.load(open('$dir/results.json'))['cases']]") \
         <(python3 -c "import json;[print({k:v for k,v in c.items() if k!='wall_time_s'}) for c in json.load(open('$work/local-2-1/results.json'))['cases']]") \
    && echo "   rows: identical to the in-process sweep" || echo "   rows: DIFFERENT from the in-process sweep"
done
