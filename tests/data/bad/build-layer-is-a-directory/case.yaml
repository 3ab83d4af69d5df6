what: "a folder given as the DEM"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["dem.tif", "is a directory, expected a"]
setup:
  folders: [dem.tif]
