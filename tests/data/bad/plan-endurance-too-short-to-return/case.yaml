what: "a returning fleet whose endurance less its reserve cannot fly one step out and back"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "fleet.endurance_h", "too short"]
