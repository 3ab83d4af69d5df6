name: tiny
region:
  crs: EPSG:32631
  extent: [380000, 4700000, 383000, 4703000]
  cell_size_m: 100
weights: {road: 0, flatness: 0, shelter: 0, vegetation: 0, history: 1}
history:
  layers:
    - {kind: tracks, path: tracks-shp/tracks.shp, sigma_m: 200}
