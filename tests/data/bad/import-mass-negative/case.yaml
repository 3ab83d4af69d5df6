what: "a probability-of-area map with negative values"
command: ["{deroa}", "map", "import", "mass.tif", "--prior-kind", "mass", "--out", "{out}"]
exit: 1
stderr: ["mass.tif", "negative"]
