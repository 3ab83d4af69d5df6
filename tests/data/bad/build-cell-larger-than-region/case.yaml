what: "region.cell_size_m (5 km) is larger than the 1 km region"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "region.cell_size_m", "larger than the region"]
