what: "fleet given twice (the first used to win: 2 UAVs planned)"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml:3:1:", "key 'fleet' is given twice (first at line 2)"]
