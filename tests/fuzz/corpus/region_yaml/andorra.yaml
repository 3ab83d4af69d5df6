# Andorra la Vella and Escaldes-Engordany, 18 km x 18 km, 100 m cells.
# Every layer kind: roads (GeoPackage), DEM (slope by Horn's method), land cover (classes ->
# vegetation and shelter), no-fly polygons with a safety buffer. Paths are relative to this file.
name: andorra
region:
  crs: EPSG:32631
  extent: [371000, 4698000, 389000, 4716000]   # xmin, ymin, xmax, ymax [m]
  cell_size_m: 100
layers:
  roads:
    path: roads.gpkg
    layer: roads
    where: "highway NOT IN ('path', 'footway', 'steps', 'bridleway')"   # roads for vehicles
  dem: {path: dem.tif}
  landcover:
    path: landcover.tif
    classes:                      # lc_code of ../shared/data/andorra (see README.md)
      0: {vegetation: 0.0, shelter: 0.0}   # no OSM land-cover polygon (unmapped)
      1: {vegetation: 1.0, shelter: 1.0}   # forest
      2: {vegetation: 0.7, shelter: 0.5}   # scrub, heath
      3: {vegetation: 0.6, shelter: 0.1}   # grass, meadow
      4: {vegetation: 0.4, shelter: 0.0}   # farmland
      5: {vegetation: 0.0, shelter: 0.0}   # water, wetland
      6: {vegetation: 0.1, shelter: 0.9}   # built-up
      7: {vegetation: 0.0, shelter: 0.2}   # bare rock, scree
      8: {vegetation: 0.2, shelter: 0.0}   # other
  no_fly: {path: no_fly.geojson, buffer_m: 150}
road_buffer:
  radius_m: 1000          # sigma = radius / 2 = 500 m = 5 cells
  normalize: line         # 1 on an isolated straight road, clamped at 1
flatness:
  max_slope_deg: 30
weights: {road: 0.7, flatness: 0.1, shelter: 0.1, vegetation: 0.1}
