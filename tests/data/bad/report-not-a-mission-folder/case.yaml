what: "the report of a folder that holds no mission.json"
command: ["{deroa}", "report", "{case}", "--out", "{out}"]
exit: 1
stderr: ["mission.json", "not found"]
