#!/usr/bin/env bash
# The whole test suite: set-up, build, then every test under ctest.
#   bash scripts/test.sh [CTEST ARGS...]        the plain suite
#   bash scripts/test.sh --all [CTEST ARGS...]  the plain suite, then the quality gates
#                                               (scripts/quality.sh: sanitizers, fuzzing,
#                                               formatting, static analysis); what CI runs
# Long runs carry the ctest label "long" and are left out here; run them with
#   ctest --test-dir build -L long
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
gates=0
if [ "${1:-}" = --all ]; then
  gates=1
  shift
fi
start=$(date +%s)
bash "$top/scripts/build.sh"
if [ $gates = 1 ]; then
  # The gates' steps; the sanitized tree builds at idle priority beside the plain suite.
  source "$top/scripts/quality.sh"
  trap stop_idle_jobs EXIT
  start_idle_jobs build_asan
fi
ctest --test-dir "$top/build" --output-on-failure -j "$(nproc)" -LE long "$@"
echo "== test: the plain suite passed in $(($(date +%s) - start)) s"
if [ $gates = 1 ]; then
  run_quality_steps
fi
