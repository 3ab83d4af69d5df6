what: "a waypoint with y = 1e300"
command: ["{deroa}", "export", "{case}", "--format", "plan", "--out", "{out}"]
exit: 1
stderr: ["mission.json", "UAV 1, waypoint 2", "uavs[0].waypoints[1]", "outside the map"]
