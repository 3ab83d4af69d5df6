what: "one DEM cell holds 1e30 m"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["dem.tif", "1 cell(s) inside the region", "outside the range of Earth's surface (-500 to 9000 m)", "1e+30 m, at x 380350, y 4700750 (map row 2, col 3)"]
