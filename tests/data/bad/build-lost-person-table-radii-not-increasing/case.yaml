what: "a lost-person table whose radii for a category do not increase"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["my-table.yaml", "categories.child.temperate-flat", "do not increase"]
