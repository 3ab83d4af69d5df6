# A person last seen 20 minutes before the search on the road east of Andorra la Vella, walking
# on the roads (1.2 m/s, leaving them at 30 % per km, then wandering at 0.3 m/s): issue 15's
# real-region moving-target case. deroa plan --map <andorra bundle> --mission walking-person.yaml
seed: 7
fleet:
  count: 3
  base_xy: [380500, 4707000]
  start_heading_deg: 90
  speed_kmh: 54
  altitude_m: 250
  endurance_h: 0.75
sensor:
  half_angle_deg: 22
  p_d: 0.9
  p_fa: 0.05
mission:
  duration_min: 30
  separation_m: 150
  comm_range_m: 5000
targets:
  last_known: {lat_lon: [42.507, 1.534], minutes_before_start: 20}
  motion:
    roads: {speed_mps: 1.2, leave_per_km: 0.3}
    diffusion: {speed_mps: 0.3}
