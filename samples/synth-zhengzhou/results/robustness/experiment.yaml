# The exact configuration of this run (after command-line overrides).
kind: robustness
mission: mission.yaml
base_seed: 5000
planners: [deroa, deroa-paper, pso, greedy, lawnmower]
robustness:
  runs: 25
  times_min: [30, 40, 50, 60, 70, 80]
  fleet_sizes: [10]
