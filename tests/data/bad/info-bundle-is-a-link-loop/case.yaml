what: "the map bundle is a symbolic link to itself"
command: ["{deroa}", "map", "info", "x.map"]
exit: 1
stderr: ["x.map", "Too many levels of symbolic links"]
setup:
  symlinks: {x.map: x.map}
