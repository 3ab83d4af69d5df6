what: "the roads layer is a valid GeoPackage without any layer"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["roads.gpkg", "GeoPackage", "no layers"]
