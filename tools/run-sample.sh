#!/usr/bin/env bash
# Runs the main job on the bundled samples: builds the Andorra prior map, and writes and builds
# the synthetic paper-sized region. Outputs go to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
deroa=${DEROA_BUILD_DIR:-build}/tools/deroa/deroa
mkdir -p out
"$deroa" map build samples/andorra/region.yaml --out out/andorra.map
echo
"$deroa" map synth --out out/synth-zhengzhou --seed 1
"$deroa" map build out/synth-zhengzhou/region.yaml --out out/synth-zhengzhou.map
echo
echo "outputs:"
echo "  out/andorra.map/           prior map bundle of the Andorra sample (preview.png to look at)"
echo "  out/synth-zhengzhou.map/   paper-sized synthetic map (118 km x 121 km, 1 km cells)"
