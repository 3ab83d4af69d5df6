what: "the output folder lies in a read-only folder"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["{out}"]
setup:
  read_only_output: true
