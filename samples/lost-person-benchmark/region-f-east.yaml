# Lost-person benchmark site f-east: a hiker's last known position at (387200, 4710100) (UTM 31N),
# the built-in mountain-hiker distance rings times where hikers go (trails, gentle slopes,
# cover), 30 m cells over the 3.6 km square around it, searched inside the 1.8 km disc.
name: lost-person-f-east
region:
  crs: EPSG:32631
  extent: [385400, 4708300, 389000, 4711900]
  cell_size_m: 30
layers:
  roads: {path: ../andorra/roads.gpkg, layer: roads}
  dem: {path: ../andorra/dem.tif}
  landcover:
    path: ../andorra/landcover.tif
    classes:                                   # as ../andorra/region.yaml
      0: {vegetation: 0.0, shelter: 0.0}
      1: {vegetation: 1.0, shelter: 1.0}
      2: {vegetation: 0.7, shelter: 0.5}
      3: {vegetation: 0.6, shelter: 0.1}
      4: {vegetation: 0.4, shelter: 0.0}
      5: {vegetation: 0.0, shelter: 0.0}
      6: {vegetation: 0.1, shelter: 0.9}
      7: {vegetation: 0.0, shelter: 0.2}
      8: {vegetation: 0.2, shelter: 0.0}
  no_fly: {path: ../andorra/no_fly.geojson, buffer_m: 60}
  search_area: {path: area-f-east.geojson}
road_buffer:
  radius_m: 300
last_known:
  xy: [387200, 4710100]
  category: hiker
  terrain: temperate-mountainous
combine: product
weights: {road: 0.4, flatness: 0.3, shelter: 0.15, vegetation: 0.15, last_known: 1}
