what: "the DEM is a symbolic link to a file that is gone"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["dem.tif", "gone.tif", "No such file or directory"]
setup:
  symlinks: {dem.tif: gone.tif}
