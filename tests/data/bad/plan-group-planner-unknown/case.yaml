what: "a fleet group naming a planner that does not exist"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "fleet.groups[0].planner", "zigzag"]
