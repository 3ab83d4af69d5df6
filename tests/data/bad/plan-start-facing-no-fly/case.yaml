what: "fleet.starts puts the second UAV just south of the Andorra la Vella no-fly zone heading north into it"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "fleet.starts[1]", "no feasible first step", "obstacle"]
