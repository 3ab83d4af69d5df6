#!/usr/bin/env bash
# Issue 17's experiment: a mixed fleet against homogeneous fleets of equal count (the mission
# files of samples/mixed-fleets/), on the paper-sized synthetic map and on the Andorra sample,
# with `deroa experiment quality` (coverage, high-probability coverage and Eq. 9 over mission
# time, simulated targets, every run's seed shared by all planners), then one table of all.
#   bash tools/mixed-fleet-experiment.sh OUT [RUNS] [DEROA]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: mixed-fleet-experiment.sh OUT [RUNS] [DEROA]}
runs=${2:-5}
deroa=$(realpath "${3:-build/tools/deroa/deroa}")
mkdir -p "$out"
out=$(realpath "$out")
"$deroa" --quiet map build samples/synth-zhengzhou/region.yaml --out "$out/synth.map" > /dev/null
"$deroa" --quiet map build samples/andorra/region.yaml --out "$out/andorra.map" > /dev/null
for region in synth andorra; do
  times=$([ "$region" = synth ] && echo "[50, 100, 150]" || echo "[30, 60, 90]")
  for fleet in mixed fixed-wing multirotor; do
    name="$region-$fleet"
    mkdir -p "$out/config"
    cp "samples/mixed-fleets/$name.yaml" "$out/config/$name.yaml"
    cat > "$out/config/$name-experiment.yaml" <<YAML
mission: $name.yaml
base_seed: 7000
planners: [deroa, greedy, lawnmower]
quality:
  times_min: $times
  runs: $runs
YAML
    "$deroa" --quiet experiment quality --map "$out/$region.map" \
      --config "$out/config/$name-experiment.yaml" --out "$out/$name" -j 2 > /dev/null
  done
done
python3 - "$out" <<'PY'
import csv, statistics, sys
out = sys.argv[1]
metrics = [("coverage", "grid coverage (Eq. 8)"), ("discovery_probability", "Eq. 9"),
           ("targets_found", "targets found (of 10)")]
lines = ["# Mixed against homogeneous fleets of 10 UAVs (deroa experiment quality)", "",
         "Mean over the runs (same seeds for every fleet and planner); every fleet returns to "
         "base and flies sorties (samples/mixed-fleets/*.yaml).", ""]
for region in ("synth", "andorra"):
    lines += [f"## {region}", "",
              "| fleet | planner | time [min] | " + " | ".join(t for _, t in metrics) + " |",
              "|---|---|---|" + "---|" * len(metrics)]
    for fleet in ("mixed", "fixed-wing", "multirotor"):
        rows = list(csv.DictReader(open(f"{out}/{region}-{fleet}/runs.csv")))
        cells = {}
        for r in rows:
            cells.setdefault((r["planner"], float(r["mission_min"])), []).append(r)
        for (planner, t), rs in sorted(cells.items(), key=lambda kv: (kv[0][0] != "deroa", kv[0])):
            vals = [statistics.mean(float(r[k]) for r in rs) for k, _ in metrics]
            lines.append(f"| {fleet} | {planner} | {t:g} | " +
                         " | ".join(f"{v:.3f}" for v in vals) + " |")
    lines.append("")
open(f"{out}/table.md", "w").write("\n".join(lines))
PY
echo "wrote $out/table.md and per fleet: $out/<region>-<fleet>/{table.md,*.png}"
