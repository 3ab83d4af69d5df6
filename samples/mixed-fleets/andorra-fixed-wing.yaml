# The homogeneous fleet of equal count: 10 of andorra-mixed.yaml's fixed-wing.
seed: 1
fleet:
  base_xy: [380500, 4707000]
  start_heading_deg: 90
  return_to_base: true
  reserve_min: 3
  groups:
    - {name: fixed-wing, count: 10, vehicle: fixed-wing, speed_kmh: 80, altitude_m: 400,
       endurance_h: 1, turnaround_min: 20, sensor: {radius_m: 300}}
sensor:
  p_d: 0.9
  p_fa: 0.05
mission:
  duration_min: 90
  separation_m: 150
  comm_range_m: 5000
