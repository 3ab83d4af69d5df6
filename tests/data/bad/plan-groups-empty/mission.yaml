fleet:
  base_xy: [380500, 4707000]
  groups: []
mission: {duration_min: 20, separation_m: 150, comm_range_m: 5000}
