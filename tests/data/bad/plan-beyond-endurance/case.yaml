what: "the mission lasts 60 min but the UAVs fly 30 min"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "mission.duration_min", "endurance"]
