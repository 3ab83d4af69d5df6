# The exact configuration of this run (after command-line overrides).
kind: runtime
mission: mission.yaml
base_seed: 5000
planners: [deroa, deroa-paper, pso, greedy, lawnmower]
runtime:
  runs: 3
  times_min: [20, 50, 80, 110, 140, 170, 200, 230, 260, 290]
  fleet_sizes: [10]
