what: "a GPX log (absolute times) for a mission without mission.start_time"
command: ["{deroa}", "update", "{mission}", "--flown", "flown.gpx", "--out", "{out}"]
exit: 1
stderr: ["flown.gpx", "mission.start_time"]
