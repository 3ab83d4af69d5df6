what: "experiment.yaml is a symbolic link to itself"
command: ["{deroa}", "experiment", "robustness", "--map", "{bundle}", "--config", "experiment.yaml", "--out", "{out}"]
exit: 1
stderr: ["experiment.yaml", "Too many levels of symbolic links"]
setup:
  symlinks: {experiment.yaml: experiment.yaml}
