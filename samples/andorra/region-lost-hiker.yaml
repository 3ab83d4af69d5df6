# A hiker reported missing east of Escaldes-Engordany: the search starts from the last known
# position (LKP) on a trail, the distance rings of lost hikers in temperate mountains
# (Koester 2008, the built-in table), and where hikers went and were seen before
# (history-tracks.gpx, history-sightings.geojson: generated, not observed; see README.md).
# The rings say how far, trails, slope, cover and history say where: combine: product.
name: andorra-lost-hiker
region:
  crs: EPSG:32631
  extent: [371000, 4698000, 389000, 4716000]   # as region.yaml
  cell_size_m: 100
layers:
  roads: {path: roads.gpkg, layer: roads}      # every highway, trails too: hikers follow them
  dem: {path: dem.tif}
  landcover:
    path: landcover.tif
    classes:                                   # as region.yaml
      0: {vegetation: 0.0, shelter: 0.0}
      1: {vegetation: 1.0, shelter: 1.0}
      2: {vegetation: 0.7, shelter: 0.5}
      3: {vegetation: 0.6, shelter: 0.1}
      4: {vegetation: 0.4, shelter: 0.0}
      5: {vegetation: 0.0, shelter: 0.0}
      6: {vegetation: 0.1, shelter: 0.9}
      7: {vegetation: 0.0, shelter: 0.2}
      8: {vegetation: 0.2, shelter: 0.0}
  no_fly: {path: no_fly.geojson, buffer_m: 150}
road_buffer:
  radius_m: 400                                # σ = 200 m: found close to linear features
history:
  as_of: 2026-06-01T00:00:00Z                  # the time the map is for
  layers:
    - {kind: tracks, path: history-tracks.gpx, sigma_m: 150, half_life_days: 365}
    - kind: sightings
      path: history-sightings.geojson
      sigma_m: 250
      half_life_days: 180
      weight_field: confidence
last_known:
  lat_lon: [42.5287254, 1.5761529]             # on a path east of Escaldes
  time: 2026-05-31T15:40:00Z
  category: hiker
  terrain: temperate-mountainous
combine: product
# Where: road 0.4, flatness 0.2, shelter 0.05, vegetation 0.05, history 0.3 (renormalized);
# how far: the rings, taken as they are (exponent 1).
weights: {road: 0.4, flatness: 0.2, shelter: 0.05, vegetation: 0.05, history: 0.3, last_known: 1}
