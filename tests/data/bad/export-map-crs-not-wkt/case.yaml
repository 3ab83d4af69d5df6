what: "map.json crs_wkt is not a CRS"
command: ["{deroa}", "export", "{case}", "--format", "csv", "--out", "{out}"]
exit: 1
stderr: ["map.json", "CRS"]
