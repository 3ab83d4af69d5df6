mission: mission.yaml
robustness: {times_min: [1], runs: 1}
