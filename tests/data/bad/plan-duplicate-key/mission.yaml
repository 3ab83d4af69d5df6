seed: 1
fleet: {count: 2}
fleet: {count: 3}
mission: {duration_steps: 5}
