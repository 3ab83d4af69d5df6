#!/usr/bin/env bash
# Runs the main job on the bundled samples: builds each prior map and plans a search on it.
# Outputs go to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
deroa=${DEROA_BUILD_DIR:-build}/tools/deroa/deroa
mkdir -p out
for region in andorra synth-zhengzhou; do
  echo "== $region: map build"
  "$deroa" map build "samples/$region/region.yaml" --out "out/$region.map"
  echo
  echo "== $region: plan"
  "$deroa" plan --map "out/$region.map" --mission "samples/$region/mission.yaml" --out "out/$region-mission"
  echo
done
echo "== andorra: fly the first 10 minutes (simulated), update, re-plan"
"$deroa" fly out/andorra-mission --until 10 --out out/andorra-flown-10
"$deroa" update out/andorra-mission --flown out/andorra-flown-10/flown.geojson \
  --reports out/andorra-flown-10/reports.geojson --out out/andorra-mission-10
echo
echo "== andorra: the mission report (open it in a browser, print it on A4 landscape)"
"$deroa" report out/andorra-mission-10 --out out/andorra-report.html
echo
echo "outputs:"
for region in andorra synth-zhengzhou; do
  echo "  out/$region.map/: prior map bundle (layers.tif, obstacles.geojson, manifest.json, preview.png, terrain.bt)"
  echo "  out/$region-mission/: mission.json, metrics.json, paths.png, posterior.png, plot-*.png, posterior.tif, map.json, mission.geojson, uav-<id>.plan"
done
echo "  out/andorra-flown-10/: flown.geojson, reports.geojson, truth.json (deroa fly)"
echo "  out/andorra-mission-10/: the mission re-planned at minute 10, with history/ (deroa update)"
echo "  out/andorra-report.html: its report, one self-contained page (deroa report)"
