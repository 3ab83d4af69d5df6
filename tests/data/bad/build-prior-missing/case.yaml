what: "the prior layer's file does not exist"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["poa.tif", "layers.prior", "not found (No such file or directory)"]
