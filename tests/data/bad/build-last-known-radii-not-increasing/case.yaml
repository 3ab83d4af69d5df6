what: "distance-ring radii that do not increase"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "last_known.radii_km", "do not increase"]
