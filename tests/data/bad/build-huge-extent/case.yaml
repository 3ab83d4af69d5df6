what: "region.extent of \u00b11e300 m: the cell count overflows"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml"]
