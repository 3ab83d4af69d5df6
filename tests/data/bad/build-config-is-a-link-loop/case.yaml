what: "region.yaml is a symbolic link to itself"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "Too many levels of symbolic links"]
setup:
  symlinks: {region.yaml: region.yaml}
