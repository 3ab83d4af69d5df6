what: "the bundle's layers.tif is cut off"
command: ["{deroa}", "map", "info", "cut.map"]
exit: 1
stderr: ["cut.map/layers.tif", "IO error"]
