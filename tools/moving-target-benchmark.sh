#!/usr/bin/env bash
# Runs the moving-target benchmark (samples/moving-targets, made by
# tools/moving-target-benchmark.py): every case with the planners and with the beam-search
# reference (tests/bench/moving_target_reference.cpp), scored by the cumulative detection
# probability P(T) of metrics.json. Prints a Markdown table (and writes it to OUT/table.md).
#   bash tools/moving-target-benchmark.sh OUT [BUILD_DIR] [BEAM]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: moving-target-benchmark.sh OUT [BUILD_DIR] [BEAM]}
build=$(realpath "${2:-build}")
beam=${3:-2000}
deroa="$build/tools/deroa/deroa"
reference="$build/tests/bench/deroa_moving_target_reference"
planners=(deroa deroa-paper pso greedy)
mkdir -p "$out"
table="$out/table.md"
{
  printf '| case | reference (beam %s) |' "$beam"
  for p in "${planners[@]}"; do printf ' %s |' "$p"; done
  printf ' deroa / reference | deroa plan [ms] |\n|---|---|'
  for _ in "${planners[@]}"; do printf -- '---|'; done
  printf -- '---|---|\n'
} > "$table"
pos() { python3 -c "import json,sys; print('%.4f' % json.load(open(sys.argv[1]))['detection']['cumulative_probability'])" "$1"; }
for case in samples/moving-targets/case-*/; do
  name=$(basename "$case")
  work="$out/$name"
  rm -rf "$work"
  mkdir -p "$work"
  "$deroa" --quiet map import "$case/belief.tif" --out "$work/belief.map" > /dev/null
  ref=$("$reference" --map "$work/belief.map" --mission "$case/mission.yaml" --beam "$beam" |
    python3 -c "import json,sys; print('%.4f' % json.load(sys.stdin)['pos'])")
  row="| $name | $ref |"
  for p in "${planners[@]}"; do
    "$deroa" --quiet plan --map "$work/belief.map" --mission "$case/mission.yaml" --planner "$p" \
      --out "$work/$p" > /dev/null
    row="$row $(pos "$work/$p/metrics.json") |"
  done
  ratio=$(python3 -c "import sys; r, d = map(float, sys.argv[1:]); print('%.3f' % (d / r if r > 0 else 1))" \
    "$ref" "$(pos "$work/deroa/metrics.json")")
  ms=$(python3 -c "import json,sys; print('%.1f' % json.load(open(sys.argv[1]))['timing_ms']['mission_total'])" \
    "$work/deroa/metrics.json")
  echo "$row $ratio | $ms |" >> "$table"
done
cat "$table"
