what: "a group giving its own P_d (the fleet shares one)"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "fleet.groups[0].sensor.p_d", "whole fleet"]
