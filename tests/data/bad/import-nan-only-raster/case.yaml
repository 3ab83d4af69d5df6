what: "the prior raster holds only NaN"
command: ["{deroa}", "map", "import", "nan.tif", "--out", "{out}"]
exit: 1
stderr: ["nan.tif", "nodata"]
