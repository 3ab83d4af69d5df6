what: "mission.yaml indents a key with a tab"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml:3:1", "a tab indents this line", "only spaces"]
