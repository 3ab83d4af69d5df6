what: "the bundle's layers.tif is a link to /dev/zero"
command: ["{deroa}", "map", "info", "x.map"]
exit: 1
stderr: ["x.map/layers.tif", "is a character device"]
setup:
  symlinks: {x.map/layers.tif: /dev/zero}
