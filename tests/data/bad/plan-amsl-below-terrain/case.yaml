what: "an AMSL flight altitude below the highest ground of the map's enterable cells (+ terrain margin)"
command: ["{deroa}", "plan", "--map", "{bundle}", "--mission", "mission.yaml", "--out", "{out}"]
exit: 1
stderr: ["mission.yaml", "fleet.altitude_m", "highest ground", "fleet.terrain_margin_m"]
