#!/usr/bin/env bash
# Runs every fuzz target of BUILD_DIR for SECONDS each (libFuzzer, -max_total_time) from its
# seed corpus (fuzz/corpus/NAME, read only; what the run finds goes to BUILD_DIR/fuzz-corpus/NAME),
# with limits: 10 s per input (a hang; TECS_FUZZ_TIMEOUT, in wall time: on a machine busy with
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
shift $(( $# > 1 ? 2 : 1 ))
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(scenario_fuzz idl_schema_fuzz cdr_decoder_fuzz mcap_reader_fuzz)
status=0
for name in "${names[@]}"; do
  corpus=$build/fuzz-corpus/$name
  artifacts=$build/fuzz-artifacts
  mkdir -p "$corpus" "$artifacts"
  log=$build/fuzz-$name.log
  started=$(date +%s)
  set +e
  ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}hard_rss_limit_mb=2048 \
  "$build/bin/$name" "$corpus" "$top/fuzz/corpus/$name" -max_total_time="$seconds" -timeout="${TECS_FUZZ_TIMEOUT:-10}" -rss_limit_mb=0 \
    -malloc_limit_mb=256 -artifact_prefix="$artifacts/$name-" -print_final_stats=1 > "$log" 2>&1
  code=$?
  set -e
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo "?")
  echo "$name: exit $code, $runs inputs in $(($(date +%s) - started)) s, coverage $cov edges, corpus $(ls "$corpus" | wc -l) new inputs"
  if [ "$code" != 0 ]; then
    tail -40 "$log"
    status=1
  fi
done
exit $status
