what: "an update that fails (UAV 4 of a 3-UAV mission) keeps the previous output of the same --out"
command: ["{deroa}", "update", "{mission}", "--flown", "flown.csv", "--out", "{out}"]
exit: 1
stderr: ["flown.csv", "UAV 4 is not in the mission"]
setup:
  previous_output: true
