# The scaling experiment's base scenario: the paper's UAVs (80 km/h, 5 km sensor radius) without
# faults, so that fleet size, mission time and bases are all that change between cells of the
# sweep. fleet.count is replaced by each fleet size and the base by the sweep's bases.
# endurance_h must cover the longest mission time: 300 min needs 5 h (longer times are refused).
seed: 1
fleet:
  count: 10
  speed_kmh: 80
  altitude_m: 5000
  endurance_h: 5
sensor:
  radius_m: 5000
mission:
  duration_min: 150
  separation_m: 2000
  comm_range_m: 50000
faults:
  mode: none
