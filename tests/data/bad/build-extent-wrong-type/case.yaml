what: "region.extent is a mapping, not four numbers"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "region.extent"]
