what: "--seed 2^64 (used to run as seed 2^64 - 1; a usage error)"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--seed", "18446744073709551616", "--out", "{out}"]
exit: 2
stderr: ["--seed", "decimal integer", "18446744073709551616"]
