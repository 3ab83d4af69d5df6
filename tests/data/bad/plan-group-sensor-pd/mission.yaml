fleet:
  base_xy: [380500, 4707000]
  groups:
    - {count: 2, speed_kmh: 54, altitude_m: 150, sensor: {radius_m: 200, p_d: 0.8}}
mission: {duration_min: 20, separation_m: 150, comm_range_m: 5000}
