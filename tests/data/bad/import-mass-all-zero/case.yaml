what: "a probability-of-area map that is 0 everywhere"
command: ["{deroa}", "map", "import", "mass.tif", "--prior-kind", "mass", "--out", "{out}"]
exit: 1
stderr: ["mass.tif", "no mass"]
