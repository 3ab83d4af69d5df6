# The paper's section-4 experiments on the paper-sized synthetic map (118 x 121 cells of 1 km).
#   deroa experiment robustness --map s.map --config samples/synth-zhengzhou/experiment.yaml --out out/robustness
# Fleet size for Tables 1-3: 10 UAVs (the paper states none; 10 is the largest fleet of its
# feasibility experiment and the fleet of mission.yaml). Faults: the mission's scheduled fault
# (UAV 3 at minute 20) unless a section sets fault_rate_per_hour (random faults).
# Seeds: run r uses seed base_seed + r for every planner (same targets, same faults). Nothing
# was tuned on these seeds: the planners keep the defaults of planner/README.md.
mission: mission.yaml
base_seed: 5000
planners: [deroa, deroa-paper, pso, greedy, lawnmower]
fleet_size: 10
feasibility:
  fleet_sizes: [2, 5, 10]
  time_min: 50
  runs: 10
  fault_rate_per_hour: 0.2
robustness:
  times_min: [30, 40, 50, 60, 70, 80]
  runs: 25
quality:
  times_min: [50, 70, 90, 110, 130, 150]
  runs: 25
runtime:
  times_min: [20, 50, 80, 110, 140, 170, 200, 230, 260, 290]
  runs: 3
