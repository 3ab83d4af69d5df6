what: "the roads layer is a symbolic link to itself"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["roads.geojson", "Too many levels of symbolic links"]
setup:
  symlinks: {roads.geojson: roads.geojson}
