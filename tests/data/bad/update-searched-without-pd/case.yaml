what: "an area searched by a ground team without its probability of detection"
command: ["{deroa}", "update", "{mission}", "--reports", "reports.csv", "--out", "{out}"]
exit: 1
stderr: ["reports.csv", "row 1", "p_d"]
