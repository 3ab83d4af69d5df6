what: "a track point two cells from the previous one"
command: ["{deroa}", "export", "{case}", "--format", "plan", "--out", "{out}"]
exit: 1
stderr: ["mission.json", "UAV 1, track point 1", "not a neighbour"]
