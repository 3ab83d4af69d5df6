what: "a returning group whose base lies in the Andorra la Vella no-fly zone"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "fleet.groups[1].base_xy", "obstacle"]
