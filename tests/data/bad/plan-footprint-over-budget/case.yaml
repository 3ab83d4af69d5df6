what: "a 2000 km sensor radius on 100 m cells: footprint tables over the default memory budget"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "sensor", "GB", "limits.max_memory_gb"]
