what: "--out is the map bundle being planned on"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{bundle}"]
exit: 1
stderr: ["an input of this run", "--out"]
