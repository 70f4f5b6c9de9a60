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

# "file": "/abs/path.cpp" and its object's depfile ("output" is relative to the build).
units_and_depfiles() {
  grep -o '"\(file\|output\)": "[^"]*"' "$build/compile_commands.json" | cut -d'"' -f4 | paste - - |
    awk -v top="$top/" -v build="$build/" '$1 ~ "^"top && $1 !~ "^"build && $1 !~ "/node_modules/" {print $1 "\t" build $2 ".d"}'
}

baseline_commit() {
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
    [ -n "$(cd "$top" && git diff --name-only "$base" -- .clang-tidy)" ]; then
    units_and_depfiles | cut -f1
    return
  fi
  changed=$(mktemp)
  changed_since "$base" > "$changed"
  while IFS=$'\t' read -r unit depfile; do
    if grep -qxF "$unit" "$changed" || { [ -f "$depfile" ] && grep -qF -f "$changed" "$depfile"; }; then echo "$unit"; fi
  done < <(units_and_depfiles)
  rm -f "$changed"
}

mapfile -t units < <(select_units)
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
