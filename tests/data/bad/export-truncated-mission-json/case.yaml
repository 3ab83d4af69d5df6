what: "mission.json is cut off"
command: ["{deroa}", "export", "{case}", "--format", "csv", "--out", "{out}"]
exit: 1
stderr: ["mission.json", "not valid JSON"]
