what: "a group's reserve larger than its endurance"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "fleet.groups[0].reserve_min", "smaller than the endurance"]
