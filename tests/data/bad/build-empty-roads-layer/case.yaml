what: "the roads layer has no features"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["roads.geojson"]
