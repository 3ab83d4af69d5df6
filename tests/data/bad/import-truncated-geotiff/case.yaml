what: "the prior GeoTIFF is cut off after 300 bytes"
command: ["{deroa}", "map", "import", "prior.tif", "--out", "{out}"]
exit: 1
stderr: ["prior.tif"]
