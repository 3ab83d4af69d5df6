#!/usr/bin/env bash
# The lost-person benchmark (samples/lost-person-benchmark/README.md): three Andorra sites, a
# 100 km flight budget shared by 1, 2 and 5 UAVs, every planner of the registry; writes
# results/runs.csv, results/table.md and the SVG plots.
#   bash tools/lost-person-benchmark.sh [OUT]   (default out/lost-person-benchmark)
set -euo pipefail
cd "$(dirname "$0")/.."
deroa=${DEROA_BUILD_DIR:-build}/tools/deroa/deroa
out=${1:-out/lost-person-benchmark}
bench=samples/lost-person-benchmark
# auto: the default planner; deroa+pos: DEROA with planner.objective: pos (detection over the
# horizon), as auto plans it.
planners="auto deroa deroa+pos deroa-spiral deroa-paper pso greedy lawnmower expanding-square sector creeping-line rings"
mkdir -p "$out"
for region in "$bench"/region-*.yaml; do
  site=$(basename "$region" .yaml); site=${site#region-}
  "$deroa" -q map build "$region" --out "$out/$site.map" > /dev/null
  lkp=$(sed -n 's/^  xy: \[\(.*\)\]$/\1/p' "$region")
  for n in 1 2 5; do
    # 100 km at 36 km/h: 10 000 UAV-seconds, shared by the fleet.
    minutes=$(python3 -c "print(round(100 / (0.6 * $n), 4))")
    mission="$out/$site-$n.yaml"
    sed -e "s/@COUNT@/$n/" -e "s/@BASE@/$lkp/" -e "s/@MINUTES@/$minutes/" "$bench/mission.yaml.in" > "$mission"
    { cat "$mission"; echo "planner: {objective: pos}"; } > "$out/$site-$n-pos.yaml"
    for planner in $planners; do
      run="$out/$site-$n-$planner"
      if [ "$planner" = deroa+pos ]; then
        "$deroa" -q plan --map "$out/$site.map" --mission "$out/$site-$n-pos.yaml" --planner deroa \
          --out "$run" > /dev/null 2>&1
      else
        "$deroa" -q plan --map "$out/$site.map" --mission "$mission" --planner "$planner" \
          --out "$run" > /dev/null 2>&1
      fi
      echo "$site $n $planner $run"
    done
  done
done > "$out/runs.txt"
python3 tools/lost-person-benchmark.py "$out/runs.txt" "$bench/results"
