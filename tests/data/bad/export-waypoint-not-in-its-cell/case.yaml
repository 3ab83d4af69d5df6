what: "a waypoint whose x/y lie 3 cells from its row/col"
command: ["{deroa}", "export", "{case}", "--format", "plan", "--out", "{out}"]
exit: 1
stderr: ["mission.json", "UAV 1, waypoint 2", "not in its cell [87, 94]"]
