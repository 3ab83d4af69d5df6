what: "--out '' (export wrote into the mission folder and exited 0)"
command: ["{deroa}", "export", "{mission}", "--format", "kml", "--out", ""]
exit: 2
stderr: ["--out", "expected a path"]
