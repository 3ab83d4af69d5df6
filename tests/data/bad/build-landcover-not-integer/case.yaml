what: "land-cover codes of 2.5: a continuous raster given as land cover"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["landcover.tif", "20 of its cells", "not whole class codes (the first 2.5)", "layers.vegetation"]
