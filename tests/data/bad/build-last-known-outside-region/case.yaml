what: "a last known position 40 km north of the region"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "last_known.lat_lon", "outside the region"]
