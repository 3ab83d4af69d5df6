what: "a drift that carries the targets across the whole map in one time step"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "targets.motion.drift", "whole map", "step_min"]
