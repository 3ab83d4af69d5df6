what: "--out is an existing folder of the user's (not a deroa mission folder)"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["{out}", "not a deroa mission folder", "mission.json"]
setup:
  unrelated_output: true
