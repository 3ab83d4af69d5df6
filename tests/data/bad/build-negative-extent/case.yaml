what: "region.extent with xmax < xmin (negative width)"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "region.extent"]
