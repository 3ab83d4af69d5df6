what: "region.cell_size_m is a word"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "region.cell_size_m"]
