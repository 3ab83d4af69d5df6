what: "road_buffer.sigma_m of 1e300 m"
command: ["{deroa}", "map", "build", "region.yaml", "--out", "{out}"]
exit: 1
stderr: ["region.yaml", "road_buffer"]
