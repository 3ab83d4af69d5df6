# A multirotor fleet from one cell: any of the 8 neighbours per step, grid-world step times,
# no separation constraint.
fleet:
  count: 5
  speed_kmh: 36
  max_turn_deg: 180
  step_time: uniform
  altitude_m: 120
  endurance_h: 0.5
sensor:
  radius_m: 150
mission:
  duration_min: 20
  separation_m: 0
  comm_range_m: 3000
