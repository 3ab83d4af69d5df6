# The paper's scenario (section 4.1.2): 10 UAVs at 80 km/h, 5 km sensor radius, 5 h endurance,
# +-45 degree turns, 150-minute mission, one UAV failing at minute 20.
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
  mode: scheduled
  scheduled: [{uav: 3, minute: 20}]
