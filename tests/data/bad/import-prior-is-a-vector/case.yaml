what: "a polygon GeoJSON given as the prior raster"
command: ["{deroa}", "map", "import", "no_fly.geojson", "--out", "{out}"]
exit: 1
stderr: ["no_fly.geojson", "is a vector file (GeoJSON), expected a raster"]
