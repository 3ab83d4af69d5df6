what: "the output file system (a 64 KB tmpfs) fills up while the mission is written"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["{out}", "No space left on device"]
setup:
  tmpfs_kb: 64
