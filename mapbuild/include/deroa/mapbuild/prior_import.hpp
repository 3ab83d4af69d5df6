// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>

#include "deroa/mapbuild/bundle.hpp"

namespace deroa::mapbuild {

/// What `deroa map import` wraps as a bundle.
struct PriorImport {
  std::filesystem::path prior;  ///< a probability raster: values in [0, 1], projected metric CRS
  std::filesystem::path obstacles;  ///< no-fly polygons (any OGR vector format); empty = none
  double buffer_m = 0.0;            ///< safety buffer around them [m]
};

/// A bundle of the raster's first band as the prior, its grid and CRS: nodata cells and cells
/// the buffered obstacles touch become obstacles (prior 0 there); the manifest records the
/// inputs with checksums.
/// @throws InputError naming the file: no CRS or not projected in metres, values outside [0, 1]
///         (with their count), only nodata, unreadable obstacles.
MapBundle importPrior(const PriorImport& source);

}  // namespace deroa::mapbuild
