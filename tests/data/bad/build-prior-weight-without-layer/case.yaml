what: "weights.prior is given but there is no layers.prior"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "weights.prior is 1", "no layer feeds that factor"]
