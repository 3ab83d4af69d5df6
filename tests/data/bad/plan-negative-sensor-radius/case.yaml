what: "sensor.radius_m is negative"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "sensor.radius_m"]
