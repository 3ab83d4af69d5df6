#!/usr/bin/env bash
# Writes every output deroa makes from the bundled samples into OUT (map bundles, plans with
# every planner, the six export formats, short runs of the four experiments), with the deroa
# binary DEROA (default build/tools/deroa/deroa). Two such folders, made by two builds, are
# compared by tools/compare-outputs.py: a change that must not alter behaviour leaves them equal.
#   bash tools/golden-outputs.sh OUT [DEROA]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: golden-outputs.sh OUT [DEROA]}
deroa=$(realpath "${2:-build/tools/deroa/deroa}")
rm -rf "$out"
mkdir -p "$out"
out=$(realpath "$out")
run() { "$deroa" --quiet "$@" > /dev/null; }

for region in andorra synth-zhengzhou; do
  run map build "samples/$region/region.yaml" --out "$out/$region.map"
  for planner in deroa deroa-paper pso greedy lawnmower; do
    run plan --map "$out/$region.map" --mission "samples/$region/mission.yaml" --planner "$planner" \
      --out "$out/$region-$planner"
  done
done
run map build samples/andorra/region-cover.yaml --out "$out/andorra-cover.map"
run map import "$out/andorra.map/layers.tif" --obstacles samples/andorra/no_fly.geojson --buffer-m 50 \
  --out "$out/andorra-imported.map"

for format in plan wpl kml geojson gpx csv; do
  run export "$out/andorra-deroa" --format "$format" --out "$out/export-$format"
done
run export "$out/andorra-deroa" --format plan --firmware ardupilot --vehicle multirotor \
  --altitude-frame amsl --margin-m 20 --out "$out/export-plan-ardupilot"

for kind in feasibility robustness quality runtime; do
  run experiment "$kind" --map "$out/synth-zhengzhou.map" --config samples/synth-zhengzhou/experiment.yaml \
    --runs 2 --times 30,50 --jobs 2 --out "$out/experiment-$kind"
done
run experiment robustness --map "$out/synth-zhengzhou.map" --config samples/synth-zhengzhou/experiment.yaml \
  --runs 2 --times 30,50 --jobs 1 --shard 0/2 --out "$out/shard-0"
run experiment robustness --map "$out/synth-zhengzhou.map" --config samples/synth-zhengzhou/experiment.yaml \
  --runs 2 --times 30,50 --jobs 1 --shard 1/2 --out "$out/shard-1"
run experiment merge --out "$out/merged" "$out/shard-0" "$out/shard-1"
echo "golden outputs: $out"
