what: "--buffer-m is negative (a usage error)"
command: ["{deroa}", "map", "import", "dem01.tif", "--buffer-m", "-5", "--out", "{out}"]
exit: 2
stderr: ["--buffer-m"]
