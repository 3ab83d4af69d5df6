# Distances from the last known position (initial planning point) within which the given share
# of lost subjects were found, per subject category and terrain. Compiled into deroa; a user's
# table in the same format (its own `source`, optionally its own `quantiles`) adds rows and
# replaces rows of the same category and terrain.
source: "Koester, R. J. (2008). Lost Person Behavior: A Search and Rescue Guide on Where to Look — for Land, Air and Water. dbS Productions. Distances from the initial planning point, ISRID data."
quantiles: [0.25, 0.50, 0.75, 0.95]   # the probabilities the radii are given for
categories:
  hiker:
    temperate-flat: [0.6, 1.8, 3.2, 9.9]          # km, one radius per quantile
    temperate-mountainous: [1.1, 3.1, 5.8, 18.3]
