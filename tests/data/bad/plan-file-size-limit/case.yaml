what: "mission.json cannot be written: the file size limit (RLIMIT_FSIZE, as on a full disk) is 4 KB"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["{out}", "mission.json", "File too large"]
setup:
  previous_output: true
  file_size_limit_kb: 4
