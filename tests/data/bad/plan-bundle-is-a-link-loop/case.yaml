what: "the map bundle is a symbolic link to itself"
command: ["{deroa}", "plan", "--map", "x.map", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["x.map", "Too many levels of symbolic links"]
setup:
  symlinks: {x.map: x.map}
