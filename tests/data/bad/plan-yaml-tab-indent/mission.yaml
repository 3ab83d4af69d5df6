fleet:
  count: 2
	speed_kmh: 54
