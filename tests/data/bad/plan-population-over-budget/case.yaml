what: "a DE population of 10^8 plans of 64 steps needs far more memory than limits.max_memory_gb"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "planner.population", "GB", "limits.max_memory_gb"]
