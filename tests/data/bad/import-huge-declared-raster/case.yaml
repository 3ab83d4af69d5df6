what: "a 8 KB sparse GeoTIFF declares 400 000 x 400 000 cells (640 GB as Float32)"
command: ["{deroa}", "map", "import", "prior.tif", "--out", "{out}"]
exit: 1
stderr: ["prior.tif", "400000 x 400000 cells", "GB of memory"]
