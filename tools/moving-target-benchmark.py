#!/usr/bin/env python3
"""Writes the moving-target benchmark set into samples/moving-targets/ (seeded, repeatable).

Each case is a folder with belief.tif (40 x 40 cells of 100 m, a Gaussian mixture of one to four
components summing to 1: one target's location) and mission.yaml: the belief drifts by one cell
every two steps in one of the 8 directions, 1 or 5 UAVs start from one cell and move one cell
per step in any direction (fleet.max_turn_deg 180, fleet.step_time uniform), a perfect one-cell
sensor (radius 0, P_d 1, P_fa 0), 20 steps, scored by the cumulative detection probability.
Needs gdal_translate (gdal-bin) to write the GeoTIFFs.

  python3 tools/moving-target-benchmark.py [OUT]   (default samples/moving-targets)
"""
import math
import os
import random
import subprocess
import sys
import tempfile

SIZE = 40
CELL_M = 100.0
SPEED_KMH = 36.0  # 10 m/s: a step of 10 s
STEPS = 20
SEEDS = range(1, 9)
FLEETS = (1, 5)
DIRECTIONS = [("north", 0, 1), ("north-east", 1, 1), ("east", 1, 0), ("south-east", 1, -1),
              ("south", 0, -1), ("south-west", -1, -1), ("west", -1, 0), ("north-west", -1, 1)]
ORIGIN = (400000.0, 4700000.0)  # UTM 31N, a plain projected CRS in metres
CRS = "EPSG:32631"


def mixture(rng):
    components = []
    for _ in range(rng.randint(1, 4)):
        components.append((rng.uniform(6, SIZE - 6), rng.uniform(6, SIZE - 6),
                           rng.uniform(2.0, 6.0), rng.uniform(0.2, 1.0)))
    grid = [[0.0] * SIZE for _ in range(SIZE)]
    for r in range(SIZE):
        for c in range(SIZE):
            grid[r][c] = sum(w * math.exp(-((r - mr) ** 2 + (c - mc) ** 2) / (2 * s * s))
                             for mr, mc, s, w in components)
    total = sum(map(sum, grid))
    return [[v / total for v in row] for row in grid], len(components)


def write_tif(path, grid):
    with tempfile.TemporaryDirectory() as tmp:
        asc = os.path.join(tmp, "belief.asc")
        with open(asc, "w") as f:
            f.write(f"ncols {SIZE}\nnrows {SIZE}\nxllcorner {ORIGIN[0]}\n"
                    f"yllcorner {ORIGIN[1]}\ncellsize {CELL_M}\n")
            for row in grid:
                f.write(" ".join(f"{v:.9g}" for v in row) + "\n")
        subprocess.run(["gdal_translate", "-q", "-of", "GTiff", "-ot", "Float32", "-a_srs", CRS,
                        asc, path], check=True)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "samples/moving-targets"
    step_s = CELL_M / (SPEED_KMH / 3.6)
    drift_mps = CELL_M / (2 * step_s)
    for seed in SEEDS:
        rng = random.Random(seed)
        grid, components = mixture(rng)
        name, de, dn = DIRECTIONS[rng.randrange(8)]
        start = (rng.randrange(SIZE), rng.randrange(SIZE))
        for uavs in FLEETS:
            case = os.path.join(out, f"case-{seed:02d}-{uavs}uav")
            os.makedirs(case, exist_ok=True)
            write_tif(os.path.join(case, "belief.tif"), grid)
            starts = ", ".join(f"[{start[0]}, {start[1]}]" for _ in range(uavs))
            with open(os.path.join(case, "mission.yaml"), "w") as f:
                f.write(f"""# Moving-target benchmark case {seed} (tools/moving-target-benchmark.py): a mixture of
# {components} Gaussian(s) drifting {name} by one cell every two steps, {uavs} UAV(s) from cell
# {list(start)}, one cell per step in any direction, a perfect one-cell sensor, {STEPS} steps.
seed: {seed}
fleet:
  count: {uavs}
  starts: [{starts}]
  speed_kmh: {SPEED_KMH:g}
  altitude_m: 50
  max_turn_deg: 180
  step_time: uniform
  endurance_h: 1
sensor: {{radius_m: 0, p_d: 1, p_fa: 0, occlusion: false}}
mission:
  duration_steps: {STEPS}
  separation_m: 0
  comm_range_m: 100000
targets:
  motion:
    drift: {{east_mps: {de * drift_mps:g}, north_mps: {dn * drift_mps:g}}}
""")
    print(f"moving-target-benchmark: {len(SEEDS) * len(FLEETS)} cases in {out}")


if __name__ == "__main__":
    main()
