what: "a history layer whose only sighting is 60 km from the region"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["seen.geojson", "history.layers[0]", "within reach of the region"]
