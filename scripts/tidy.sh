#!/usr/bin/env bash
# clang-tidy (.clang-tidy) over the project's translation units in BUILD_DIR's
# compile_commands.json; any finding fails (WarningsAsErrors).
#   bash scripts/tidy.sh BUILD_DIR          the units changed since the clean baseline
#   bash scripts/tidy.sh BUILD_DIR --all    every unit (then record HEAD in .clang-tidy-baseline)
# The baseline (.clang-tidy-baseline) names the commit at which every unit was last found
# clean. A unit is checked again when it, or a project header it includes (from the build's
# depfiles), changed since then, committed or not. Everything is checked when the baseline is
# not in the history or .clang-tidy itself changed. A whole-tree run takes about 25 min on 2
# cores, a typical change's a minute or two (docs/quality.md).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" && pwd)
mode=${2:-changed}
jobs=${TECS_JOBS:-$(nproc)}
[ -f "$build/compile_commands.json" ] || { echo "tidy: $build/compile_commands.json missing (configure the build first)" >&2; exit 2; }

# Each unit's source file and its object's depfile (the object from the command's -o, relative
# to the entry's directory): "SOURCE<tab>DEPFILE" for the project's own sources.
units_and_depfiles() {
  python3 -c '
import json, os, shlex, sys
entries, top, build = json.load(open(sys.argv[1])), sys.argv[2], sys.argv[3]
for e in entries:
    source = e["file"]
    if not source.startswith(top) or source.startswith(build) or "/node_modules/" in source:
        continue
    words = shlex.split(e["command"])
    print(source + "\t" + os.path.join(e["directory"], words[words.index("-o") + 1]) + ".d")
' "$build/compile_commands.json" "$top/" "$build/"
}

baseline_commit() {
  [ -f "$top/.clang-tidy-baseline" ] || return 0
  sed -n 's/^\([0-9a-f]\{40\}\).*/\1/p' "$top/.clang-tidy-baseline" 2>/dev/null | head -1
}

# The project files changed since COMMIT, committed, staged or not, and new ones: absolute paths.
changed_since() {
  (cd "$top" && { git diff --name-only "$1" --; git ls-files --others --exclude-standard; } | sort -u | sed "s|^|$top/|")
}

select_units() {
  local base changed
  base=$(baseline_commit)
  if [ "$mode" = --all ] || [ -z "$base" ] || ! (cd "$top" && git cat-file -e "$base^{commit}" 2>/dev/null) ||
    [ -n "$(cd "$top" && git diff --name-only "$base" -- .clang-tidy '*/.clang-tidy')" ]; then
    units_and_depfiles | cut -f1
    return
  fi
  changed=$(mktemp)
  changed_since "$base" > "$changed"
  # A unit is checked again when it, or a file its depfile lists (paths normalised: a header
  # included as "../support/x.hpp" is tests/support/x.hpp), changed.
  units_and_depfiles | python3 -c '
import os, sys
changed = set(os.path.normpath(l.strip()) for l in open(sys.argv[1]) if l.strip())
for line in sys.stdin:
    unit, depfile = line.rstrip("\n").split("\t")
    deps = {unit}
    if os.path.exists(depfile):
        text = open(depfile).read().replace("\\\n", " ")
        deps |= {os.path.normpath(w) for w in text.split(":", 1)[-1].split()}
    if deps & changed:
        print(unit)
' "$changed"
  rm -f "$changed"
}

mapfile -t units < <(select_units | sort -u)
total=$(units_and_depfiles | wc -l)
echo "clang-tidy: ${#units[@]} of $total translation units (baseline $(baseline_commit | cut -c1-12)${mode:+, $mode})"
[ ${#units[@]} -gt 0 ] || exit 0
log=$build/clang-tidy.log
set +e
printf '%s\n' "${units[@]}" | xargs -P "$jobs" -n 1 clang-tidy -p "$build" --quiet > "$log" 2>&1
status=$?
set -e
grep -E '^/.*: (warning|error):' "$log" | sort -u || true
if [ $status != 0 ]; then
  echo "clang-tidy: findings above (full output: $log); fix them, or NOLINT(check) with a comment saying why" >&2
  exit 1
fi
echo "clang-tidy: no finding"

