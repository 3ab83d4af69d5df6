what: "a probability-of-area prior layer with a negative cell"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["mass.tif", "layers.prior", "1 cells hold negative", "non-negative mass"]
