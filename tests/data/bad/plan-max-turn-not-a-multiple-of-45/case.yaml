what: "fleet.max_turn_deg is 60: a step turns in 45 degree steps, up to 45, 90, 135 or 180"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml:1:61", "fleet.max_turn_deg", "45, 90, 135 or 180", "found 60"]
