what: "the output folder lies in a read-only folder"
command: ["{deroa}", "export", "{case}", "--format", "csv", "--out", "{out}"]
exit: 1
stderr: ["{out}"]
setup:
  read_only_output: true
