# The mixed fleet scaled to the Andorra sample (100 m cells, 18 km): 4 fixed-wing at 80 km/h
# with 300 m sensors (1 h) and 6 multirotors at 40 km/h with 100 m sensors (25 min batteries,
# swapped in 10 min), from a base near Andorra la Vella, all coming home.
seed: 1
fleet:
  base_xy: [380500, 4707000]
  start_heading_deg: 90
  return_to_base: true
  reserve_min: 3
  groups:
    - {name: fixed-wing, count: 4, vehicle: fixed-wing, speed_kmh: 80, altitude_m: 400,
       endurance_h: 1, turnaround_min: 20, sensor: {radius_m: 300}}
    - {name: multirotor, count: 6, vehicle: multirotor, speed_kmh: 40, altitude_m: 150,
       endurance_h: 0.42, turnaround_min: 10, max_turn_deg: 90, sensor: {radius_m: 100}}
sensor:
  p_d: 0.9
  p_fa: 0.05
mission:
  duration_min: 90
  separation_m: 150
  comm_range_m: 5000
