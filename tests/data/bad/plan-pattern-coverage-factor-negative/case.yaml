what: "a search pattern's coverage factor below 0"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "planner.pattern.coverage_factor", "> 0"]
