# 1500 m AMSL over Andorra (valleys ~840 m, peaks ~2900 m): it would fly into the mountains.
fleet: {count: 1, altitude_m: 1500, altitude_reference: amsl, speed_kmh: 54, endurance_h: 0.5}
sensor: {half_angle_deg: 22}
mission: {duration_min: 3, separation_m: 150, comm_range_m: 5000}
