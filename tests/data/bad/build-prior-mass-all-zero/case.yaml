what: "a probability-of-area prior layer that is 0 in the whole region"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["mass.tif", "layers.prior", "no mass"]
