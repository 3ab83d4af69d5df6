# Moving-target benchmark case 3 (tools/moving-target-benchmark.py): a mixture of
# 2 Gaussian(s) drifting south-east by one cell every two steps, 5 UAV(s) from cell
# [12, 30], one cell per step in any direction, a perfect one-cell sensor, 20 steps.
seed: 3
fleet:
  count: 5
  starts: [[12, 30], [12, 30], [12, 30], [12, 30], [12, 30]]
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
    drift: {east_mps: 5, north_mps: -5}
