#!/usr/bin/env bash
# The main job: set-up, build, then the paper's two runs — the 20-orbit station keeping and the
# 1 km -> 5 km crawl — through the multi-process DDS stack in lockstep, each analysed as the
# paper does (Figs. 4-7, spectra, a report beside the paper's numbers). Prints where the
# reports are.
#   bash scripts/run.sh                  # both paper runs
#   bash scripts/run.sh SCENARIO.yaml    # one scenario of your own, out/<name>/
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/scripts/build.sh" >/dev/null
tecs="$top/build/bin/tecs"

if [ $# -gt 0 ]; then
  scenarios=("$@")
else
  scenarios=("$top/scenarios/station_keeping.yaml" "$top/scenarios/crawl_1km_to_5km.yaml")
fi

reports=()
for scenario in "${scenarios[@]}"; do
  name=$(basename "$scenario" .yaml)
  out="$top/out/$name"
  echo "== $name: through the stack (tecs launch), then tecs analyze"
  # --pin: the nodes on CPUs in the layout measured fastest for lockstep (docs/dds.md).
  "$tecs" launch "$scenario" --out "$out" --pin
  "$tecs" analyze "$out"
  reports+=("$out/analysis/report.html")
done

echo
echo "Reports (open in a browser; Markdown beside each):"
for r in "${reports[@]}"; do echo "  $r"; done
