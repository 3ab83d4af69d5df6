what: "experiment.yaml holds only a comment"
command: ["{deroa}", "experiment", "robustness", "--map", "{bundle}", "--config", "experiment.yaml", "--out", "{out}"]
exit: 1
stderr: ["experiment.yaml", "is empty"]
