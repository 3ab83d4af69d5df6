fleet: {count: 1, altitude_m: 250, speed_kmh: 54, endurance_h: 0.5}
sensor: {half_angle_deg: 22}
mission: {duration_min: 3, separation_m: 150, comm_range_m: 5000}
targets:
  motion:
    drift: [{from_min: 0, east_mps: 1, north_mps: 0}, {from_min: 20, east_mps: 0, north_mps: 1}, {from_min: 10, east_mps: 1, north_mps: 1}]
