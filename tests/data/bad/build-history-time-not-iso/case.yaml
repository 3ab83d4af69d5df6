what: "a sighting whose time is not an ISO 8601 date-time"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["seen.geojson", "feature 0", "key 'time'", "ISO 8601", "last tuesday"]
