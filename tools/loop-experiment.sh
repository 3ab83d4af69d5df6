#!/usr/bin/env bash
# What re-planning on reports gains: for each ground-truth seed, fly the first plan unchanged
# (deroa fly to the mission end) and fly it in the loop (fly every INTERVAL minutes, deroa update,
# fly the re-plan), on the same targets and the same deviations; compare targets found, time to
# the first true detection and the flown grid coverage at the mission end (equal flight time).
#
#   tools/loop-experiment.sh MAP_BUNDLE MISSION_YAML OUT [SEEDS] [INTERVAL_MIN] [-- FLY_OPTIONS...]
#
# SEEDS: how many ground truths (default 10, seeds 1..SEEDS); INTERVAL_MIN default 10. FLY_OPTIONS
# go to every deroa fly (e.g. --fail 1@8 --wind-mps 1,0). Writes OUT/runs.csv (one row per seed and
# strategy) and prints the medians.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
deroa=${DEROA:-${DEROA_BUILD_DIR:-$here/build}/tools/deroa/deroa}
[ $# -ge 3 ] || { sed -n 2,12p "$0" >&2; exit 2; }
map=$1 mission=$2 out=$3
shift 3
seeds=10 interval=10
if [ $# -gt 0 ] && [ "$1" != "--" ]; then seeds=$1; shift; fi
if [ $# -gt 0 ] && [ "$1" != "--" ]; then interval=$1; shift; fi
[ "${1:-}" = "--" ] && shift
fly_options=("$@")

mkdir -p "$out"
"$deroa" -q plan --map "$map" --mission "$mission" --out "$out/plan" > /dev/null
duration_min=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['scenario']['duration_s']/60)" "$out/plan/mission.json")

for seed in $(seq 1 "$seeds"); do
  run="$out/seed-$seed"
  rm -rf "$run" && mkdir -p "$run"
  # As planned: one flight to the end, then an update only to count the flown looks.
  "$deroa" -q fly "$out/plan" --seed "$seed" "${fly_options[@]}" --out "$run/unchanged-fly" > /dev/null
  "$deroa" -q update "$out/plan" --flown "$run/unchanged-fly/flown.geojson" \
    --reports "$run/unchanged-fly/reports.geojson" --out "$run/unchanged-end" > /dev/null 2>&1
  # In the loop: fly, update, fly the re-plan, ...
  current="$out/plan" k=0 until=0
  while python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < float(sys.argv[2]) - 1e-9 else 1)" "$until" "$duration_min"; do
    k=$((k + 1))
    until=$(python3 -c "import sys; print(min(float(sys.argv[1]) * int(sys.argv[2]), float(sys.argv[3])))" "$interval" "$k" "$duration_min")
    "$deroa" -q fly "$current" --seed "$seed" --until "$until" "${fly_options[@]}" --out "$run/loop-fly-$k" > /dev/null
    "$deroa" -q update "$current" --flown "$run/loop-fly-$k/flown.geojson" \
      --reports "$run/loop-fly-$k/reports.geojson" --out "$run/loop-$k" > /dev/null 2>&1
    current="$run/loop-$k"
  done
done

python3 - "$out" "$seeds" <<'PY'
import csv, glob, json, os, statistics, sys
out, seeds = sys.argv[1], int(sys.argv[2])
rows = []
for seed in range(1, seeds + 1):
    run = os.path.join(out, f"seed-{seed}")
    for strategy, flights, end in (
        ("unchanged", [os.path.join(run, "unchanged-fly")], os.path.join(run, "unchanged-end")),
        ("re-planned", sorted(glob.glob(os.path.join(run, "loop-fly-*")), key=lambda p: int(p.rsplit("-", 1)[1])),
         max(glob.glob(os.path.join(run, "loop-[0-9]*")), key=lambda p: int(p.rsplit("-", 1)[1]))),
    ):
        first = {}  # target cell -> first true detection [s] over the flights
        total = 0
        for f in flights:
            truth = json.load(open(os.path.join(f, "truth.json")))
            total = len(truth["targets"])
            for t in truth["targets"]:
                if t["found"]:
                    key = (t["row"], t["col"])
                    first[key] = min(first.get(key, 1e18), t["first_detection_s"])
        cov = json.load(open(os.path.join(end, "history", "history.json")))["updates"][-1]["flown_coverage_eq8"]
        rows.append({"seed": seed, "strategy": strategy, "targets": total, "found": len(first),
                     "first_detection_min": round(min(first.values()) / 60, 2) if first else "",
                     "flown_coverage": round(cov["coverage"], 4)})
with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]), lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
print(f"{'strategy':<12} {'targets found (median)':>24} {'first detection [min] (median)':>32} {'flown coverage Eq. 8 (median)':>31}")
for strategy in ("unchanged", "re-planned"):
    r = [x for x in rows if x["strategy"] == strategy]
    fd = [x["first_detection_min"] for x in r if x["first_detection_min"] != ""]
    print(f"{strategy:<12} {statistics.median(x['found'] for x in r):>17} of {r[0]['targets']:<4} "
          f"{(statistics.median(fd) if fd else float('nan')):>32.2f} {statistics.median(x['flown_coverage'] for x in r):>31.4f}")
print(f"({len(rows) // 2} ground-truth seeds; runs.csv has every run)")
PY
