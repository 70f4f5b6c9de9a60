#!/usr/bin/env bash
# Runs every fuzz target of BUILD_DIR for SECONDS each (libFuzzer, -max_total_time) from its
# seed corpus (fuzz/corpus/NAME, read only; what the run finds goes to BUILD_DIR/fuzz-corpus/NAME),
# TECS_FUZZ_JOBS targets at a time (default 1; each libFuzzer process is one thread), with
# limits: 10 s per input (a hang; TECS_FUZZ_TIMEOUT, in wall time: on a machine busy with
# other work give more, or a starved input is taken for a hang), 2 GB of memory, no single
# allocation above 256 MB. The memory limit is AddressSanitizer's (hard_rss_limit_mb), not
# libFuzzer's -rss_limit_mb: libFuzzer prints a heap profile before it saves the input, and on
# a 2 GB sanitized heap that ran for more than 20 minutes and saved nothing; ASan's limit ends
# the run at once, and libFuzzer's death callback saves the input as a crash-.
# A finding leaves its input in BUILD_DIR/fuzz-artifacts/NAME- and fails the run; make it a
# regression test (docs/quality.md).
#   bash fuzz/run_fuzzers.sh BUILD_DIR [SECONDS] [NAME...]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" && pwd)
seconds=${2:-60}
shift $(($# > 1 ? 2 : 1))
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(scenario_fuzz idl_schema_fuzz cdr_decoder_fuzz mcap_reader_fuzz)
parallel=${TECS_FUZZ_JOBS:-1}

# One target's run: its log in BUILD_DIR/fuzz-NAME.log, its summary line in BUILD_DIR/fuzz-NAME.result;
# exits with libFuzzer's status.
fuzz_one() {  # NAME
  local name=$1 corpus=$build/fuzz-corpus/$1 artifacts=$build/fuzz-artifacts log=$build/fuzz-$1.log
  local started code runs cov
  mkdir -p "$corpus" "$artifacts"
  started=$(date +%s)
  set +e
  ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}hard_rss_limit_mb=2048 \
    "$build/bin/$name" "$corpus" "$top/fuzz/corpus/$name" -max_total_time="$seconds" -timeout="${TECS_FUZZ_TIMEOUT:-10}" -rss_limit_mb=0 \
    -malloc_limit_mb=256 -artifact_prefix="$artifacts/$name-" -print_final_stats=1 > "$log" 2>&1
  code=$?
  set -e
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo "?")
  echo "$name: exit $code, $runs inputs in $(($(date +%s) - started)) s, coverage $cov edges, corpus $(ls "$corpus" | wc -l) new inputs" \
    > "$build/fuzz-$name.result"
  return $code
}

# Runs the targets, at most $parallel at once; prints each one's summary as it ends (and a
# failed one's log's end).
status=0
declare -A name_of=()
finish_one() {
  local code=0 pid name
  wait -n -p pid || code=$?
  name=${name_of[$pid]}
  unset "name_of[$pid]"
  cat "$build/fuzz-$name.result"
  if [ $code != 0 ]; then
    tail -40 "$build/fuzz-$name.log"
    status=1
  fi
}
for name in "${names[@]}"; do
  while [ ${#name_of[@]} -ge "$parallel" ]; do finish_one; done
  fuzz_one "$name" &
  name_of[$!]=$name
done
while [ ${#name_of[@]} -gt 0 ]; do finish_one; done
exit $status
