fleet:
  groups:
    - {count: 2, speed_kmh: 54, altitude_m: 150, base_xy: [430000, 4707000]}
mission: {duration_min: 20, separation_m: 150, comm_range_m: 5000}
