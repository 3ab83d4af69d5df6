what: "a negative diffusion speed of the targets"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "targets.motion.diffusion.speed_mps", ">= 0"]
