mission: mission.yaml
robustness:
	times_min: [30]
