what: "a zero-byte mission.yaml (it planned 10 UAVs with every default, for 96 s)"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "is empty"]
