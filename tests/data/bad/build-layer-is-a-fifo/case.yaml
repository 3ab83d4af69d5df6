what: "the roads layer is a named pipe (a reader blocks)"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["roads.geojson", "is a FIFO"]
setup:
  fifos: [roads.geojson]
