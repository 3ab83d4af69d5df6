what: "metrics.json is cut off"
command: ["{deroa}", "report", "{case}", "--out", "{out}"]
exit: 1
stderr: ["metrics.json", "not valid JSON"]
