name: tiny
region:
  crs: EPSG:32631
  extent: [380000, 4700000, 381000, 4701000]
  cell_size_m: 100
layers:
  roads: {path: roads.geojson}
  no_fly: {path: no_fly.gpkg, where: "landuze = 'residential'"}
drop_factors: [flatness, shelter, vegetation]
