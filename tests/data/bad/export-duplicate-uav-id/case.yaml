what: "two UAVs with id 1"
command: ["{deroa}", "export", "{case}", "--format", "plan", "--out", "{out}"]
exit: 1
stderr: ["mission.json", "UAV id 1 is given twice", "uavs[0]", "uavs[1]"]
