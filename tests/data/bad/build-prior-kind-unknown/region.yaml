name: tiny
region:
  crs: EPSG:32631
  extent: [380000, 4700000, 381000, 4701000]
  cell_size_m: 100
layers:
  prior: {path: prior.tif, kind: density}
weights: {road: 0, flatness: 0, shelter: 0, vegetation: 0, prior: 1}
