what: "region.crs is geographic (degrees), not a metric projection"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "region.crs", "projected"]
