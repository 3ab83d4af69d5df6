what: "mission.json key uavs is a string"
command: ["{deroa}", "export", "{case}", "--format", "csv", "--out", "{out}"]
exit: 1
stderr: ["mission.json", "'uavs'", "array"]
