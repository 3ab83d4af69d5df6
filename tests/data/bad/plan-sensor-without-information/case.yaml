what: "P_d = P_fa = 1: every look reports a target, the posterior equals the prior"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "sensor.p_d", "greater than 'sensor.p_fa'"]
