what: "layers.prior is given but weights.prior keeps its default 0"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "'layers.prior' is given but weights.prior is 0"]
