what: "experiment.yaml indents a key with a tab"
command: ["{deroa}", "experiment", "robustness", "--map", "{bundle}", "--config", "experiment.yaml", "--out", "{out}"]
exit: 1
stderr: ["experiment.yaml:3:1", "a tab indents this line", "only spaces"]
