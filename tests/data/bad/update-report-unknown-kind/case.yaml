what: "a report of a kind deroa does not know"
command: ["{deroa}", "update", "{mission}", "--reports", "reports.geojson", "--out", "{out}"]
exit: 1
stderr: ["reports.geojson", "feature 1", "kind", "sighting"]
