what: "a search pattern's datum inside the Andorra la Vella no-fly zone"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "planner.pattern.datum_xy", "obstacle"]
