# Speed/memory benchmark of `deroa map build` (issue 2): 10 000 x 10 000 cells of 10 m over
# 100 km around Andorra, real roads from ../shared/data, sigma = 2.5 km = 250 cells.
# The DEM and land cover cover only the central 36 km; outside they are nodata (filled with 0).
#   /usr/bin/time -v build/tools/deroa/deroa map build tests/bench/andorra-10k.yaml --out /tmp/a10k.map
name: andorra-10k
region:
  crs: EPSG:32631
  extent: [336045, 4662055, 436045, 4762055]
  cell_size_m: 10
layers:
  roads: {path: ../../../shared/data/andorra/roads.gpkg, layer: roads}
  dem: {path: ../../../shared/data/andorra/dem.tif}
  landcover:
    path: ../../../shared/data/andorra/landcover_osm.tif
    classes:
      0: {vegetation: 0.0, shelter: 0.0}
      1: {vegetation: 1.0, shelter: 1.0}
      2: {vegetation: 0.7, shelter: 0.5}
      3: {vegetation: 0.6, shelter: 0.1}
      4: {vegetation: 0.4, shelter: 0.0}
      5: {vegetation: 0.0, shelter: 0.0}
      6: {vegetation: 0.1, shelter: 0.9}
      7: {vegetation: 0.0, shelter: 0.2}
      8: {vegetation: 0.2, shelter: 0.0}
road_buffer: {sigma_m: 2500}
