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
#          seed corpus in fuzz/corpus, two at a time; a crash, leak, timeout or allocation past
#          the limits fails
#   bash scripts/quality.sh [STEP...]   (default: every step, in that order)
# A test run keeps about one of the two CPUs busy (its longest part, the DDS stack tests, runs
# one stack at a time), so the next steps' trees build beside it at idle priority: build-tsan
# and build-fuzz while the sanitized suite runs (and build-asan while the plain suite runs,
# when scripts/test.sh --all sources this file). A step whose tree was not started that way
# builds it itself.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${TECS_JOBS:-$(nproc)}

# Any finding ends the program with an error: the test that met it fails.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1:suppressions=$top/scripts/tsan.supp}

# Sanitizer builds with clang at -O1 with line tables only: half the compile time of -O2 -g
# (measured on the heaviest file, 9 s against 18 s), stack traces with file and line all the
# same; linked by lld (the sanitized test binaries are large, and GNU ld links them slowly).
configure() {  # DIR ARGS...
  local dir=$1
  shift
  CC=clang CXX=clang++ cmake -S "$top" -B "$top/$dir" -DTECS_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=None \
    -DCMAKE_C_FLAGS="-O1 -g1" -DCMAKE_CXX_FLAGS="-O1 -g1" -DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=lld "$@" > /dev/null
}

# Each sanitized tree: configure and build what its step runs.
build_asan() {
  configure build-asan -DTECS_SANITIZE=address,undefined
  cmake --build "$top/build-asan" -j "$jobs"
}
build_tsan() {
  configure build-tsan -DTECS_SANITIZE=thread
  cmake --build "$top/build-tsan" -j "$jobs" --target tecs_threads_tests
}
build_fuzz() {
  configure build-fuzz -DTECS_FUZZ=ON
  cmake --build "$top/build-fuzz" -j "$jobs" --target fuzzers
}

# Builds started at idle priority: tree name -> pid, and the log each writes.
declare -A idle_build_pid=()
idle_build_log() { mkdir -p "$top/build-$1" && echo "$top/build-$1/idle-build.log"; }

# Starts the trees' builds, one after another, in a session of their own whose scheduling
# group runs at nice 19 (Linux's autogroup; plain nice where there is none), so that a test
# beside them gets the CPU whenever it wants it.
start_idle_builds() {  # TREE...
  local tree
  for tree in "$@"; do
    : > "$(idle_build_log "$tree")"
  done
  setsid -w bash "$top/scripts/quality.sh" --idle-build "$@" &
  for tree in "$@"; do
    idle_build_pid[$tree]=$!
  done
}

# Waits until the tree's idle build is done (its log shown if it failed), or builds it now.
await_build() {  # TREE
  local tree=$1 pid=${idle_build_pid[$1]:-} log
  if [ -z "$pid" ]; then
    "build_$tree"
    return
  fi
  unset "idle_build_pid[$tree]"
  log=$(idle_build_log "$tree")
  until grep -q "^== idle build: $tree done" "$log"; do
    if ! kill -0 "$pid" 2> /dev/null && ! grep -q "^== idle build: $tree done" "$log"; then
      echo "== quality: build-$tree failed (built at idle priority; its log, $log):" >&2
      cat "$log" >&2
      return 1
    fi
    sleep 2
  done
}

# On the way out, idle builds still running stop: their session's process group, by the pid
# of its leader, this shell's own background job.
stop_idle_builds() {
  local pid
  for pid in $(jobs -p); do
    kill -- "-$pid" 2> /dev/null || kill "$pid" 2> /dev/null || true
  done
}

step_asan() {
  await_build asan
  start_idle_builds tsan fuzz
  ctest --test-dir "$top/build-asan" --output-on-failure -j "$jobs" -LE long --timeout 900
}

step_tsan() {
  await_build tsan
  ctest --test-dir "$top/build-tsan" --output-on-failure -j "$jobs" -L threads --timeout 900
}

step_fuzz() {
  await_build fuzz
  TECS_FUZZ_JOBS=${TECS_FUZZ_JOBS:-$jobs} bash "$top/fuzz/run_fuzzers.sh" "$top/build-fuzz" "${TECS_FUZZ_SECONDS:-60}"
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

run_quality_steps() {  # [STEP...]
  local steps=("$@") step start
  [ ${#steps[@]} -gt 0 ] || steps=(format asan tidy tsan fuzz)
  for step in "${steps[@]}"; do
    start=$(date +%s)
    echo "== quality: $step"
    "step_$step"
    echo "== quality: $step passed in $(($(date +%s) - start)) s"
  done
}

# The idle builds' own process: lower its session's priority, then build each tree in turn.
idle_build_main() {  # TREE...
  echo 19 > /proc/self/autogroup 2> /dev/null || renice -n 19 $$ > /dev/null
  local tree start
  for tree in "$@"; do
    start=$(date +%s)
    "build_$tree" >> "$(idle_build_log "$tree")" 2>&1
    echo "== idle build: $tree done in $(($(date +%s) - start)) s" >> "$(idle_build_log "$tree")"
    echo "== quality: build-$tree built at idle priority in $(($(date +%s) - start)) s"
  done
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  if [ "${1:-}" = --idle-build ]; then
    shift
    idle_build_main "$@"
  else
    trap stop_idle_builds EXIT
    run_quality_steps "$@"
  fi
fi
