region:
  extent: [380000, 4700000,
  cell_size_m: 100
