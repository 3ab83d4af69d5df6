what: "a time-discount factor of 0 per km (nothing found after the first metre would count)"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "discount_per_km", "(0, 1]"]
