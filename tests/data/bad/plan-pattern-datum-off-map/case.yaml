what: "a search pattern's datum 11 km east of the Andorra map"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "planner.pattern.datum_xy", "off the map"]
