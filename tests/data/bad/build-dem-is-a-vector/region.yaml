name: tiny
region:
  crs: EPSG:32631
  extent: [380000, 4700000, 381000, 4701000]
  cell_size_m: 100
layers:
  roads: {path: roads.geojson}
  dem: {path: no_fly.geojson}
road_buffer: {sigma_m: 200}
weights: {road: 0.8, flatness: 0.2, shelter: 0, vegetation: 0}
