what: "the --search-area polygon lies 10 km away from the map"
command: ["{deroa}", "map", "import", "dem01.tif", "--search-area", "area.geojson", "--out", "{out}"]
exit: 1
stderr: ["area.geojson", "no search-area polygon within the map"]
