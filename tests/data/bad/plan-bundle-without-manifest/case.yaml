what: "the map bundle lost its manifest.json (an incomplete copy)"
command: ["{deroa}", "plan", "--map", "tiny.map", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["tiny.map/manifest.json", "missing", "incomplete"]
