what: "an existence prior layer with a value of 1.25"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["prior.tif", "layers.prior", "1 cells hold values outside [0,1]", "set layers.prior.kind: mass"]
