what: "mission.duration_steps of 100000 steps of 100 m at 54 km/h exceeds the endurance"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "mission.duration_steps", "endurance"]
