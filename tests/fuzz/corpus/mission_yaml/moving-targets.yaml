fleet: {count: 2, speed_kmh: 36, max_turn_deg: 180, step_time: uniform}
sensor: {radius_m: 0, p_d: 1, p_fa: 0}
mission: {duration_steps: 20, separation_m: 0, comm_range_m: 100000}
targets:
  motion:
    drift: [{from_min: 0, east_mps: 5, north_mps: 0}, {from_min: 2, east_mps: 0, north_mps: -5}]
    diffusion: {speed_mps: 1}
    step_min: 0.5
  last_known: {lat_lon: [42.5, 1.5], minutes_before_start: 10}
planner: {objective: pos}
