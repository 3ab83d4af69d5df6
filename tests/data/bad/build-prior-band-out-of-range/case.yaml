what: "layers.prior.band names a band the one-band raster does not have"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["prior.tif", "layers.prior", "no band 2"]
