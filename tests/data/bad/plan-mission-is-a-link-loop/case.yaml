what: "mission.yaml is a symbolic link to itself"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "Too many levels of symbolic links"]
setup:
  symlinks: {mission.yaml: mission.yaml}
