# The exact configuration of this run (after command-line overrides).
kind: scaling
mission: mission.yaml
base_seed: 7000
planners: [deroa, deroa-paper, pso, greedy, lawnmower]
scaling:
  runs: 5
  times_min: [30, 150, 300]
  fleet_sizes: [2, 10, 30, 100]
  bases: [1, 4]
