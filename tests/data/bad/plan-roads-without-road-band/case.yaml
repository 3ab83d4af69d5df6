what: "targets moving on the roads of an imported map, which has no road band"
command: ["{deroa}", "plan", "--map", "imported.map", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "targets.motion.roads", "no road_buffer band"]
