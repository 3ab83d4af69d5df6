what: "the DEM GeoTIFF has no CRS"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["dem-nocrs.tif", "CRS"]
