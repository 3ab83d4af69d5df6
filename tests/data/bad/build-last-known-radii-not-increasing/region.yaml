name: tiny
region:
  crs: EPSG:32631
  extent: [380000, 4700000, 383000, 4703000]
  cell_size_m: 100
weights: {road: 0, flatness: 0, shelter: 0, vegetation: 0, last_known: 1}
last_known: {lat_lon: [42.455, 1.56], radii_km: [0.6, 1.8, 1.2, 9.9]}
