what: "a fleet group given the planner auto, which chooses for the whole fleet"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "fleet.groups[0].planner", "auto", "whole fleet"]
