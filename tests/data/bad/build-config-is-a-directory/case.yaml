what: "a folder given where region.yaml is expected"
command: ["{deroa}", "map", "build", "{case}", "--out", "{out}"]
exit: 1
stderr: ["{case}: is a directory, expected a YAML file"]
