fleet: {count: 2}
mission: {duration_min: 10, separation_m: 150, comm_range_m: 5000}
