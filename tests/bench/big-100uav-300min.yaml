# The large case: 100 UAVs x 300 min on a 400 km x 400 km synthetic map of 1 km cells.
#   deroa map synth --out big --width-km 400 --height-km 400 --cell-m 1000   # seed 1
#   deroa map build big/region.yaml --out big.map
#   /usr/bin/time -v deroa plan --map big.map --mission tests/bench/big-100uav-300min.yaml --out big-plan
# One base (the map centre), default start heading, no faults.
seed: 1
fleet:
  count: 100
  speed_kmh: 80
  altitude_m: 5000
  endurance_h: 5
sensor:
  radius_m: 5000
mission:
  duration_min: 300
  separation_m: 2000
  comm_range_m: 50000
faults:
  mode: none
