what: "the roads Shapefile has no .prj (no CRS)"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["roads.shp", "CRS"]
