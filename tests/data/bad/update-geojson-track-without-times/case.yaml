what: "a GeoJSON track with no time per vertex"
command: ["{deroa}", "update", "{mission}", "--flown", "flown.geojson", "--out", "{out}"]
exit: 1
stderr: ["flown.geojson", "feature 1", "times_s"]
