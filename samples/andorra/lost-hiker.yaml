# Four multirotors search for the missing hiker of region-lost-hiker.yaml, from a base on the
# road below the last known position, for 40 minutes.
#   deroa map build samples/andorra/region-lost-hiker.yaml --out out/lost-hiker.map
#   deroa plan --map out/lost-hiker.map --mission samples/andorra/lost-hiker.yaml --out out/lost-hiker
seed: 11
fleet:
  count: 4
  base_xy: [382600, 4708900]
  start_heading_deg: 45        # north-east, towards the last known position
  speed_kmh: 54
  altitude_m: 300              # above the ground: the ridges east of Escaldes are steep
  endurance_h: 0.75
sensor:
  half_angle_deg: 18.5         # R = h·tan θ ≈ 100 m
  p_d: 0.9
  p_fa: 0.05
mission:
  duration_min: 40
  separation_m: 150
  comm_range_m: 5000
  targets: 10
