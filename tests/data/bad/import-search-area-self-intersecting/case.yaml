what: "the --search-area polygon is a bow-tie (its edges cross)"
command: ["{deroa}", "map", "import", "dem01.tif", "--search-area", "area.geojson", "--out", "{out}"]
exit: 1
stderr: ["area.geojson", "self-intersect"]
