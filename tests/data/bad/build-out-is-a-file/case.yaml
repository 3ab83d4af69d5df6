what: "--out is a regular file: the map was built and only then not written"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "notes.txt"]
exit: 1
stderr: ["notes.txt", "exists and is not a folder"]
