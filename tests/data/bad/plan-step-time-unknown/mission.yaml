fleet: {count: 2, base_xy: [380500, 4707000], step_time: per-cell, speed_kmh: 54, altitude_m: 120, endurance_h: 0.5}
mission: {duration_min: 3, separation_m: 150, comm_range_m: 5000}
