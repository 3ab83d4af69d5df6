what: "the vegetation raster holds only NaN (no nodata value set)"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["nan.tif"]
