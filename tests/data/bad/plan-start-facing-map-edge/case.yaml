what: "fleet.starts puts the UAV on the northern edge heading north: every first step leaves the map"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "fleet.starts[0]", "no feasible first step", "off the map"]
