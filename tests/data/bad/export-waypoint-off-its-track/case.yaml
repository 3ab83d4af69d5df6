what: "a waypoint moved with its row/col to a cell its track never visits"
command: ["{deroa}", "export", "{case}", "--format", "plan", "--out", "{out}"]
exit: 1
stderr: ["mission.json", "UAV 1, waypoint 2", "not the track point it names"]
