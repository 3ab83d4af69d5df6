what: "a drift table whose times go backwards"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "targets.motion.drift[2].from_min", "increase"]
