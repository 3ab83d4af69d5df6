what: "a folder given where experiment.yaml is expected"
command: ["{deroa}", "experiment", "robustness", "--map", "{bundle}", "--config", "{case}", "--out", "{out}"]
exit: 1
stderr: ["{case}: is a directory, expected a YAML file"]
