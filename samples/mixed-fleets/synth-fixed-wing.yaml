# The homogeneous fleet of equal count: 10 of synth-mixed.yaml's fixed-wing.
seed: 1
fleet:
  return_to_base: true
  reserve_min: 5
  groups:
    - {name: fixed-wing, count: 10, vehicle: fixed-wing, speed_kmh: 80, altitude_m: 5000,
       endurance_h: 5, turnaround_min: 30, sensor: {radius_m: 5000}}
sensor:
  p_d: 0.9
  p_fa: 0.05
mission:
  duration_min: 150
  separation_m: 2000
  comm_range_m: 50000
