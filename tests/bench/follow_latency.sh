#!/usr/bin/env bash
# Re-plan latency of deroa update --follow: plans the paper-sized sample mission (10 UAVs,
# 150 min), flies its first FLY_MIN minutes with deroa fly, feeds the positions and reports as
# JSON lines in time order, and prints the median and 90th percentile of latency_ms over the
# first EVENTS re-plans, for each --horizon-min given and for the whole remaining mission.
#
#   tests/bench/follow_latency.sh [EVENTS] [FLY_MIN] [HORIZONS...]    (defaults 100 30 30 60)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
deroa=${DEROA:-${DEROA_BUILD_DIR:-$here/build}/tools/deroa/deroa}
events=${1:-100} fly_min=${2:-30}
shift $(( $# < 2 ? $# : 2 ))
horizons=("$@")
[ ${#horizons[@]} -gt 0 ] || horizons=(30 60)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$deroa" -q map build "$here/samples/synth-zhengzhou/region.yaml" --out "$work/zz.map" > /dev/null
"$deroa" -q plan --map "$work/zz.map" --mission "$here/samples/synth-zhengzhou/mission.yaml" --out "$work/m0" > /dev/null
"$deroa" -q fly "$work/m0" --until "$fly_min" --out "$work/f" > /dev/null
python3 - "$work/f" "$events" > "$work/events.jsonl" <<'PY'
import json, sys
flown = json.load(open(sys.argv[1] + "/flown.geojson"))
reports = json.load(open(sys.argv[1] + "/reports.geojson"))
ev = []
for f in flown["features"]:
    coords = f["geometry"]["coordinates"]
    coords = [coords] if f["geometry"]["type"] == "Point" else coords
    for (lon, lat), t in zip(coords, f["properties"]["times_s"]):
        ev.append({"type": "position", "uav": f["properties"]["uav"], "time_s": t, "lat": lat, "lon": lon})
for f in reports["features"]:
    p = f["properties"]
    e = {"type": p["kind"], "uav": p["uav"], "time_s": p["time_s"]}
    if f["geometry"]:
        e["lon"], e["lat"] = f["geometry"]["coordinates"]
    ev.append(e)
ev.sort(key=lambda e: e["time_s"])
for e in ev[: 3 * int(sys.argv[2])]:
    print(json.dumps(e))
PY
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
for h in "${horizons[@]}" full; do
  opt=(--horizon-min "$h"); [ "$h" = full ] && opt=(--horizon-min 100000)  # beyond the end
  rm -rf "$work/live"
  # head stops reading after EVENTS lines: deroa then ends on SIGPIPE, which is expected here.
  { "$deroa" update "$work/m0" --follow --out "$work/live" "${opt[@]}" < "$work/events.jsonl" 2> /dev/null || true; } |
    head -n "$events" | python3 -c "
import json, statistics, sys
lat = sorted(json.loads(l)['latency_ms'] for l in sys.stdin)
print(f'horizon $h min: {len(lat)} re-plans, latency median {statistics.median(lat):.1f} ms, '
      f'90th percentile {lat[int(0.9 * (len(lat) - 1))]:.1f} ms, max {lat[-1]:.1f} ms')"
done
