what: "the third waypoint's time before the second's"
command: ["{deroa}", "export", "{case}", "--format", "plan", "--out", "{out}"]
exit: 1
stderr: ["mission.json", "UAV 1, waypoint 3", "not after the previous waypoint"]
