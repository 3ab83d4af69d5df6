what: "the prior raster is a symbolic link to itself"
command: ["{deroa}", "map", "import", "prior.tif", "--out", "{out}"]
exit: 1
stderr: ["prior.tif", "Too many levels of symbolic links"]
setup:
  symlinks: {prior.tif: prior.tif}
