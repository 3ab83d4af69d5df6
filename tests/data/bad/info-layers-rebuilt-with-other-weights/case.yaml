what: "layers.tif replaced by that of a rebuild of the same grid with other weights"
command: ["{deroa}", "map", "info", "w.map"]
exit: 1
stderr: ["w.map/layers.tif", "w.map/manifest.json", "(damaged, or from another bundle)", "rebuild the bundle"]
