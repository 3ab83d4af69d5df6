what: "--seed -1 (used to run as seed 2^64 - 1; a usage error)"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--seed", "-1", "--out", "{out}"]
exit: 2
stderr: ["--seed", "decimal integer", "-1"]
