what: "a terrain: section without layers.dem (it would be ignored)"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "terrain", "layers.dem"]
