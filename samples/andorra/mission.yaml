# Three small multirotors searching the Andorra sample map (180 x 180 cells of 100 m).
seed: 7
fleet:
  count: 3
  base_xy: [380500, 4707000]   # near Andorra la Vella; UAVs take the nearest free cells
  start_heading_deg: 90        # east
  speed_kmh: 54
  altitude_m: 250
  endurance_h: 0.75
sensor:
  half_angle_deg: 22           # R = h·tan θ ≈ 100 m: the cell below and its neighbours
  p_d: 0.9
  p_fa: 0.05
mission:
  duration_min: 30
  separation_m: 150            # d_1
  comm_range_m: 5000           # d_2
  targets: 10
faults:
  mode: scheduled
  scheduled: [{uav: 3, minute: 20}]
