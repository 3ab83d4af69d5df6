what: "--out '' (it said the output would replace an input)"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", ""]
exit: 2
stderr: ["--out", "expected a path"]
