what: "a bow-tie no-fly polygon (its edges cross)"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["no_fly.geojson", "self-intersect"]
