what: "--out /dev/null: the plan ran to the end and only then failed"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "/dev/null"]
exit: 1
stderr: ["/dev/null", "exists and is not a folder"]
