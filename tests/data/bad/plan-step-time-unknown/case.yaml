what: "fleet.step_time is neither distance nor uniform"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "fleet.step_time", "distance", "uniform", "'per-cell'"]
