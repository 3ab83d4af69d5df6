# The exact configuration of this run (after command-line overrides).
mission: mission.yaml
base_seed: 5000
planners: [deroa, pso, greedy, lawnmower]
robustness:
  runs: 25
  times_min: [30, 40, 50, 60, 70, 80]
  fleet_sizes: [10]
