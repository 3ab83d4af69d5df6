what: "mission.json key format is a number"
command: ["{deroa}", "export", "{case}", "--format", "csv", "--out", "{out}"]
exit: 1
stderr: ["mission.json", "deroa-mission/1"]
