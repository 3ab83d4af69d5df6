what: "layers.no_fly.where matches no feature (used to give zero no-fly polygons, exit 0)"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["no_fly.geojson", "key 'layers.no_fly.where'", "no feature of layer 'no_fly' matches", "landuse = 'airport'"]
