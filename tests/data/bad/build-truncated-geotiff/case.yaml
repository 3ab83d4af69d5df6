what: "the DEM GeoTIFF is cut off after 300 bytes"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["dem.tif", "IO error"]
