fleet: {count: 1, base_xy: [380500, 4707000], speed_kmh: 54, altitude_m: 150, endurance_h: 0.5, return_to_base: true, turnaround_min: -5}
mission: {duration_min: 20, separation_m: 150, comm_range_m: 5000}
