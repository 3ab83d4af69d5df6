what: "a folder given where mission.yaml is expected (used to plan with every default)"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "{case}", "--out", "{out}"]
exit: 1
stderr: ["{case}: is a directory, expected a YAML file"]
