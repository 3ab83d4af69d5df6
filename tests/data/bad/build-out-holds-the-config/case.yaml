what: "--out is the folder holding region.yaml and its layers (it would be replaced whole)"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{case}"]
exit: 1
stderr: ["region.yaml", "an input of this run", "--out"]
