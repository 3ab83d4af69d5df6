what: "two region blocks (the first used to win without a word)"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml:7:1:", "key 'region' is given twice (first at line 2)"]
