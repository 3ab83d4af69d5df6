fleet: {count: 100000000000}
