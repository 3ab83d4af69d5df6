what: "the history tracks Shapefile has no .prj (no CRS)"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["tracks.shp", "has no CRS"]
