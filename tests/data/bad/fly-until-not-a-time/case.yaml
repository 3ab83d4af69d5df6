what: "deroa fly --until that is neither minutes nor an ISO 8601 time"
command: ["{deroa}", "fly", "{mission}", "--until", "noon", "--out", "{out}"]
exit: 1
stderr: ["--until", "noon"]
