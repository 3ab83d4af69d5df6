what: "the DEM marks three voids with -32768 but does not declare it as nodata"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["dem.tif", "3 cell(s) inside the region", "-32768 m, at x 380550, y 4700450 (map row 5, col 5)", "gdal_edit.py -a_nodata"]
