what: "region.yaml indents a key with a tab"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml:4:1", "a tab indents this line", "only spaces"]
