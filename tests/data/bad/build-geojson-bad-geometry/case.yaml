what: "a no-fly feature whose polygon ring has only two points"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["no_fly.geojson"]
