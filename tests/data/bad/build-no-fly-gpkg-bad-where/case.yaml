what: "a typo in layers.no_fly.where on a GeoPackage (used to give zero no-fly polygons, exit 0)"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["no_fly.gpkg", "key 'layers.no_fly.where'", "invalid attribute filter", "no such column: landuze"]
