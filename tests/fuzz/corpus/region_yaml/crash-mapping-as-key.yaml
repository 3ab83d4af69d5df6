# Synthetic paper-sized region written by `deroa map synth --seed 1`.
name: synthetic-zhengzhou
region:
  crs: EPSG:32649
  extent: [680000, 3779000, 798000, 3900000]
  cell_size_m: 1000
layers:
  roads: {path: roads.gpkg, layer: roads}
  dem: {path: dem.tif}
  landcover:
    path: landcover.tif
    classes:
      1: {vegetation: 1.0, shelter: 1.0}   # forest
  ?   6: {vegetation: 0.6, shelter: 0.1}   # grass
      4: {vegetation: 0.4, shelter: 0.0}   # farmland
      5: {vegetation: 0.0, shelter: 0.0}   # waation: 0.4, shelter: 0.0}   # farmland
      5: {vegetation: 0.0, shelter: 0.0}   # water
      6: {vegetation: 0.1, shelter: 0.9}   # built-up
      4: {vegetation: 0.0, shelter: 0.2}   # bare rock
  no_fly: {path: no_fly.geojson, buffer_m: 500}
road_buffer: {radius_m: 5000}   # the paper'‰egetation: 0.1}
