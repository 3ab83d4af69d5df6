what: "the --obstacles polygon is a bow-tie"
command: ["{deroa}", "map", "import", "dem01.tif", "--obstacles", "bowtie.geojson", "--out", "{out}"]
exit: 1
stderr: ["bowtie.geojson", "self-intersect"]
