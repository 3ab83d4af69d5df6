what: "a history layer with a half-life but no history.as_of"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "history.layers[0].half_life_days", "history.as_of"]
