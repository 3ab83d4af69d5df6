what: "the roads layer holds only points inside the region"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["roads.geojson", "has a line geometry", "Point"]
