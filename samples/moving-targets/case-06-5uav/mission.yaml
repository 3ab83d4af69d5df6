# Moving-target benchmark case 6 (tools/moving-target-benchmark.py): a mixture of
# 1 Gaussian(s) drifting north-west by one cell every two steps, 5 UAV(s) from cell
# [23, 20], one cell per step in any direction, a perfect one-cell sensor, 20 steps.
seed: 6
fleet:
  count: 5
  starts: [[23, 20], [23, 20], [23, 20], [23, 20], [23, 20]]
  speed_kmh: 36
  altitude_m: 50
  max_turn_deg: 180
  step_time: uniform
  endurance_h: 1
sensor: {radius_m: 0, p_d: 1, p_fa: 0, occlusion: false}
mission:
  duration_steps: 20
  separation_m: 0
  comm_range_m: 100000
targets:
  motion:
    drift: {east_mps: -5, north_mps: 5}
