#!/usr/bin/env bash
# CI's quality gates beyond the plain suite (docs/quality.md), each timed; the sanitized ones
# in a build folder of their own, made with clang (half gcc's compile time under the sanitizers):
#   format clang-format --dry-run --Werror over every C++ file of the repository
#   asan   build-asan: every target with AddressSanitizer and UndefinedBehaviorSanitizer, the
#          whole default suite (ctest -LE long), DDS stack tests included
#   tidy   clang-tidy (.clang-tidy) over build-asan's translation units changed since the
#          clean baseline (.clang-tidy-baseline; `bash scripts/tidy.sh build-asan --all`: all)
#   tsan   build-tsan: ThreadSanitizer over the tests of the multi-threaded parts (ctest label
#          `threads`: the command inbox, rate groups, the log, DDS listeners, the MCAP writer,
#          the sweep's workers)
#   fuzz   build-fuzz (clang): every libFuzzer target for TECS_FUZZ_SECONDS (default 60) from its
#          seed corpus in fuzz/corpus; a crash, leak, timeout or allocation past the limits fails
#   bash scripts/quality.sh [STEP...]   (default: every step, in that order)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
jobs=${TECS_JOBS:-$(nproc)}
steps=("$@")
[ ${#steps[@]} -gt 0 ] || steps=(format asan tidy tsan fuzz)

# Any finding ends the program with an error: the test that met it fails.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1:suppressions=$top/scripts/tsan.supp}

# Sanitizer builds with clang at -O1 with line tables only: half the compile time of -O2 -g
# (measured on the heaviest file, 9 s against 18 s), stack traces with file and line all the
# same; linked by lld (the sanitized test binaries are large, and GNU ld links them slowly).
configure() {  # DIR ARGS...
  local dir=$1; shift
  CC=clang CXX=clang++ cmake -S "$top" -B "$top/$dir" -DTECS_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=None \
    -DCMAKE_C_FLAGS="-O1 -g1" -DCMAKE_CXX_FLAGS="-O1 -g1" -DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=lld "$@" > /dev/null
}

step_asan() {
  configure build-asan -DTECS_SANITIZE=address,undefined
  cmake --build "$top/build-asan" -j "$jobs"
  ctest --test-dir "$top/build-asan" --output-on-failure -j "$jobs" -LE long --timeout 900
}

step_tsan() {
  configure build-tsan -DTECS_SANITIZE=thread
  cmake --build "$top/build-tsan" -j "$jobs" --target tecs_threads_tests
  ctest --test-dir "$top/build-tsan" --output-on-failure -j "$jobs" -L threads --timeout 900
}

step_fuzz() {
  configure build-fuzz -DTECS_FUZZ=ON
  cmake --build "$top/build-fuzz" -j "$jobs" --target fuzzers
  bash "$top/fuzz/run_fuzzers.sh" "$top/build-fuzz" "${TECS_FUZZ_SECONDS:-60}"
}

step_tidy() {
  [ -f "$top/build-asan/compile_commands.json" ] || configure build-asan -DTECS_SANITIZE=address,undefined
  cmake --build "$top/build-asan" --target tecs_idl_types_generate > /dev/null  # the generated IDL header the units include
  bash "$top/scripts/tidy.sh" "$top/build-asan"
}

step_format() {
  local files
  mapfile -t files < <(cd "$top" && git ls-files '*.cpp' '*.hpp' '*.h' '*.c' | grep -v '^tests/bridge/node_modules/')
  (cd "$top" && clang-format --dry-run --Werror "${files[@]}")
  echo "clang-format: ${#files[@]} files formatted as .clang-format says"
}

for step in "${steps[@]}"; do
  start=$(date +%s)
  echo "== quality: $step"
  "step_$step"
  echo "== quality: $step passed in $(( $(date +%s) - start )) s"
done
