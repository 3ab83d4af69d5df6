what: "a polygon GeoJSON given as the DEM"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["no_fly.geojson", "is a vector file (GeoJSON), expected a raster"]
