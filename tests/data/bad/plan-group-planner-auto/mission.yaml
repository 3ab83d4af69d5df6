fleet:
  altitude_m: 250
  speed_kmh: 54
  endurance_h: 0.5
  groups: [{count: 1, planner: auto}]
sensor: {half_angle_deg: 22}
mission: {duration_min: 3, separation_m: 150, comm_range_m: 5000}
