what: "the report's --out is a folder"
command: ["{deroa}", "report", "{mission}", "--out", "{case}"]
exit: 1
stderr: ["{case}", "is a folder"]
