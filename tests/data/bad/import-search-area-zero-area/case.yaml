what: "the --search-area polygon has zero area (its vertices on one line)"
command: ["{deroa}", "map", "import", "dem01.tif", "--search-area", "area.geojson", "--out", "{out}"]
exit: 1
stderr: ["area.geojson", "not a simple ring"]
