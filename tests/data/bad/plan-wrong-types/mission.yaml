fleet: {count: three}
