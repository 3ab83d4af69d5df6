what: "a last known position with a subject category the table does not have"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "last_known.category", "unicyclist", "hiker"]
