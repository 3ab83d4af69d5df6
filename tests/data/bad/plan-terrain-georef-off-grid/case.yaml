what: "the manifest places the terrain model 1000 km east of the map grid"
command: ["{deroa}", "plan", "--map", "g.map", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["g.map/manifest.json", "its terrain model covers x 1380000 .. 1381000", "not the grid of layers.tif (x 380000 .. 381000"]
