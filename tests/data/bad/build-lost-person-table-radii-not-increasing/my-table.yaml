source: "my notes"
quantiles: [0.25, 0.50, 0.75, 0.95]
categories:
  child:
    temperate-flat: [0.3, 0.2, 1.0, 2.0]
