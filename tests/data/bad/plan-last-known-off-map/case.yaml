what: "a last known position (Paris) off the Andorra map"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "targets.last_known.lat_lon", "off the map"]
