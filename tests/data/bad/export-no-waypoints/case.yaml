what: "a UAV without waypoints"
command: ["{deroa}", "export", "{case}", "--format", "csv", "--out", "{out}"]
exit: 1
stderr: ["mission.json", "uavs[0].waypoints", "empty"]
