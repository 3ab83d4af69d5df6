# The homogeneous fleet of equal count: 10 of synth-mixed.yaml's multirotors.
seed: 1
fleet:
  return_to_base: true
  reserve_min: 5
  groups:
    - {name: multirotor, count: 10, vehicle: multirotor, speed_kmh: 40, altitude_m: 1000,
       endurance_h: 1, turnaround_min: 15, max_turn_deg: 90, sensor: {radius_m: 1000}}
sensor:
  p_d: 0.9
  p_fa: 0.05
mission:
  duration_min: 150
  separation_m: 2000
  comm_range_m: 50000
