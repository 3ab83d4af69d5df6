# Issue 17's mixed fleet on the paper-sized map (samples/synth-zhengzhou, 1 km cells): 4
# fixed-wing at 80 km/h with 5 km sensors (5 h) and 6 multirotors at 40 km/h with 1 km sensors
# (1 h batteries, swapped in 15 min), all from the map centre, all coming home.
seed: 1
fleet:
  return_to_base: true
  reserve_min: 5
  groups:
    - {name: fixed-wing, count: 4, vehicle: fixed-wing, speed_kmh: 80, altitude_m: 5000,
       endurance_h: 5, turnaround_min: 30, sensor: {radius_m: 5000}}
    - {name: multirotor, count: 6, vehicle: multirotor, speed_kmh: 40, altitude_m: 1000,
       endurance_h: 1, turnaround_min: 15, max_turn_deg: 90, sensor: {radius_m: 1000}}
sensor:
  p_d: 0.9
  p_fa: 0.05
mission:
  duration_min: 150
  separation_m: 2000
  comm_range_m: 50000
