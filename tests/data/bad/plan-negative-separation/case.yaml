what: "mission.separation_m is negative (0 is allowed: no separation constraint)"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "mission.separation_m", ">= 0"]
