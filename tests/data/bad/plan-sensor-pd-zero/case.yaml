what: "P_d = P_fa = 0: the sensor never reports anything"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "sensor.p_d", "(0)", "greater than 'sensor.p_fa' (0)"]
