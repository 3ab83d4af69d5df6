what: "the output folder lies in a read-only folder"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["{out}"]
setup:
  read_only_output: true
