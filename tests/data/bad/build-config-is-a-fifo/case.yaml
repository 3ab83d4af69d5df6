what: "region.yaml is a named pipe"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "is a FIFO", "expected a YAML file"]
setup:
  fifos: [region.yaml]
