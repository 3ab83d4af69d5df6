what: "a search pattern's track spacing of 0 m"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "planner.pattern.spacing_m", "> 0"]
