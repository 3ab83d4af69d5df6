name: poa
region:
  extent_of: prior
  cell_size_m: 100
layers:
  prior: {path: poa.tif, band: 1, kind: mass}
  vegetation: {path: veg.tif}
combine: product
weights: {road: 0, flatness: 0, shelter: 0, vegetation: 1, prior: 0.5}
drop_factors: [shelter]
