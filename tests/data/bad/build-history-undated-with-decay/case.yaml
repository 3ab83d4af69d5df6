what: "a decaying history layer with a sighting without a time and no default_time"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["seen.geojson", "feature 0", "key 'time' is missing", "default_time"]
