name: tiny
region:
  crs: EPSG:32631
  extent: [380000, 4700000, 383000, 4703000]
  cell_size_m: 100
weights: {road: 0, flatness: 0, shelter: 0, vegetation: 0, history: 1}
history:
  as_of: 2026-06-01T00:00:00Z
  layers:
    - {kind: sightings, path: seen.geojson, sigma_m: 200, half_life_days: 30}
