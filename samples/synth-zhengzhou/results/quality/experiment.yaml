# The exact configuration of this run (after command-line overrides).
kind: quality
mission: mission.yaml
base_seed: 5000
planners: [deroa, deroa-paper, pso, greedy, lawnmower]
quality:
  runs: 25
  times_min: [50, 70, 90, 110, 130, 150]
  fleet_sizes: [10]
