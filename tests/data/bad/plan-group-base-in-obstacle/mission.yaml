fleet:
  return_to_base: true
  groups:
    - {count: 1, speed_kmh: 54, altitude_m: 150, endurance_h: 0.5, base_xy: [380500, 4707000]}
    - {count: 1, speed_kmh: 54, altitude_m: 150, endurance_h: 0.5, base_xy: [378800, 4707000]}
mission: {duration_min: 20, separation_m: 150, comm_range_m: 5000}
