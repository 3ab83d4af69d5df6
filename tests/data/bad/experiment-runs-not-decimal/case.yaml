what: "--runs 0x10 (CLI11 alone reads it as 16; a usage error)"
command: ["{deroa}", "experiment", "robustness", "--map", "{bundle}", "--config", "experiment.yaml", "--runs", "0x10", "--out", "{out}"]
exit: 2
stderr: ["--runs", "decimal integer", "0x10"]
