what: "the DEM file does not exist"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["dem.tif", "not found (No such file or directory)"]
