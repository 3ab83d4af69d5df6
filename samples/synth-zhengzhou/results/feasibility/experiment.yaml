# The exact configuration of this run (after command-line overrides).
kind: feasibility
mission: mission.yaml
base_seed: 5000
planners: [deroa, deroa-paper, pso, greedy, lawnmower]
feasibility:
  runs: 10
  times_min: [50]
  fleet_sizes: [2, 5, 10]
  fault_rate_per_hour: 0.20000000000000001
