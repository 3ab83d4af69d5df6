what: "region.yaml is not valid YAML (an unclosed list)"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml:", "YAML"]
