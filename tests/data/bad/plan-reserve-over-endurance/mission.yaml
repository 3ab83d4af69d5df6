fleet:
  base_xy: [380500, 4707000]
  return_to_base: true
  groups:
    - {count: 2, speed_kmh: 54, altitude_m: 150, endurance_h: 0.5, reserve_min: 40}
mission: {duration_min: 20, separation_m: 150, comm_range_m: 5000}
