seed: 1
fleet: {count: 2}
mission: {duration_steps: 5}
