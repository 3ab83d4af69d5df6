what: "the DEM is a link to /dev/zero"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["dem.tif", "is a character device, expected a"]
setup:
  symlinks: {dem.tif: /dev/zero}
