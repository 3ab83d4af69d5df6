what: "a sighting dated after history.as_of"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["seen.geojson", "feature 0", "time", "after history.as_of"]
