what: "the mission folder is a symbolic link to itself"
command: ["{deroa}", "export", "m", "--format", "kml", "--out", "{out}"]
exit: 1
stderr: ["m", "Too many levels of symbolic links"]
setup:
  symlinks: {m: m}
