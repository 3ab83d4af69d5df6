what: "the bundle's manifest.json is not JSON"
command: ["{deroa}", "map", "info", "odd.map"]
exit: 1
stderr: ["odd.map/manifest.json", "JSON"]
