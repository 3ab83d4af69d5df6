# The same region with continuous vegetation and shelter cover rasters (fractions in [0,1],
# derived from the land cover with gdal_calc.py, see README.md) instead of the class table.
name: andorra-cover
region:
  extent_of: vegetation   # the region is the extent of this layer, in its CRS
  cell_size_m: 250
layers:
  roads: {path: roads.gpkg, layer: roads}
  dem: {path: dem.tif}
  vegetation: {path: vegetation.tif, range: [0, 1]}
  shelter: {path: shelter.tif}
  # no landcover here: vegetation and shelter come from the rasters above
  no_fly: {path: no_fly.geojson}
road_buffer: {sigma_m: 500}
