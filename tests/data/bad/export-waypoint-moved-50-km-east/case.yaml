what: "a waypoint moved 50 km east, off the 18 km map"
command: ["{deroa}", "export", "{case}", "--format", "plan", "--out", "{out}"]
exit: 1
stderr: ["mission.json", "UAV 1, waypoint 2", "outside the map"]
