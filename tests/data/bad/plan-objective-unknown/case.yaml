what: "an unknown planner objective"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "planner.objective", "auto, reward or pos", "fastest"]
