what: "terrain.bt replaced by a model of the same region at another resolution"
command: ["{deroa}", "map", "info", "t.map"]
exit: 1
stderr: ["t.map/terrain.bt", "t.map/manifest.json", "(damaged, or from another bundle)"]
