what: "fleet.starts puts the UAV inside the Andorra la Vella no-fly zone"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "fleet.starts[0]", "obstacle"]
