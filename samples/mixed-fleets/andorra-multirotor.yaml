# The homogeneous fleet of equal count: 10 of andorra-mixed.yaml's multirotors.
seed: 1
fleet:
  base_xy: [380500, 4707000]
  start_heading_deg: 90
  return_to_base: true
  reserve_min: 3
  groups:
    - {name: multirotor, count: 10, vehicle: multirotor, speed_kmh: 40, altitude_m: 150,
       endurance_h: 0.42, turnaround_min: 10, max_turn_deg: 90, sensor: {radius_m: 100}}
sensor:
  p_d: 0.9
  p_fa: 0.05
mission:
  duration_min: 90
  separation_m: 150
  comm_range_m: 5000
