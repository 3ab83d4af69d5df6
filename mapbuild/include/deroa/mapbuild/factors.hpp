// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <string>

#include "deroa/geometry/raster.hpp"

namespace deroa::mapbuild {

/// Slope [degrees] by Horn's method (3×3 weighted differences, as `gdaldem slope`), from a DEM
/// in metres on a grid of `cell_size` metres. A cell is NaN when its 3×3 window holds a NaN;
/// edge cells use the nearest inner values (replicated border).
geometry::Raster<float> slopeDegrees(const geometry::Raster<float>& dem);

/// Terrain flatness p_s = clamp(1 − slope / max_slope_deg, 0, 1); NaN stays NaN.
geometry::Raster<float> flatnessFromSlope(const geometry::Raster<float>& slope_deg,
                                          double max_slope_deg);

/// Linear map of [lo, hi] onto [0,1], clamped; NaN stays NaN.
geometry::Raster<float> normalizedToUnit(const geometry::Raster<float>& raster, double lo,
                                         double hi);

/// NaN-aware mean over k×k blocks: cell (r,c) of the result is the mean of the non-NaN cells of
/// block (r,c) of `fine`, NaN when all are NaN. `coarse` fixes the output grid.
geometry::Raster<float> blockMean(const geometry::Raster<float>& fine, int k,
                                  const geometry::GridSpec& coarse);

/// Replaces NaN by `fill`; returns how many cells were filled.
long fillNaN(geometry::Raster<float>& raster, float fill);

/// Minimum and maximum over non-NaN cells (NaN, NaN when there are none).
std::pair<double, double> finiteRange(const geometry::Raster<float>& raster);

/// The NaN cells of a raster read from a layer, by where they lie.
struct MissingCells {
  long voids = 0;    ///< wholly inside the layer's footprint: the layer has no data there
  long outside = 0;  ///< reaching past the footprint: the grid is larger than the layer
  long total() const { return voids + outside; }
};

/// Counts the NaN cells of `raster`; `footprint` is the layer's extent [xmin, ymin, xmax, ymax]
/// in the raster's CRS.
MissingCells missingCells(const geometry::Raster<float>& raster,
                          const std::array<double, 4>& footprint);

/// "3 cells on voids of dem.tif and 4 cells outside it", for the notes of a build.
std::string describeMissing(const MissingCells& missing, const std::string& layer_name);

}  // namespace deroa::mapbuild
