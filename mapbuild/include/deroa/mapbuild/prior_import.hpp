// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "deroa/mapbuild/bundle.hpp"

namespace deroa::mapbuild {

/// What an imported raster's values are.
enum class PriorKind {
  /// The probability that a target is in the cell, each in [0, 1] (deroa's prior p).
  Existence,
  /// Probability of area: the share of the target's location probability in the cell (summing
  /// to 1), or any non-negative weights. Read as p = m / max m: the same relative map scaled
  /// to a peak of 1, so Eq. 9 (which normalizes p to one target) is unchanged and the
  /// high-probability threshold τ marks the cells of at least τ times the peak density.
  Mass,
};

/// What `deroa map import` wraps as a bundle.
struct PriorImport {
  std::filesystem::path prior;  ///< a raster in a projected metric CRS
  PriorKind kind = PriorKind::Existence;
  std::filesystem::path obstacles;    ///< no-fly polygons (any OGR vector format); empty = none
  double buffer_m = 0.0;              ///< safety buffer around them [m]
  std::filesystem::path search_area;  ///< search-area polygons (any OGR format); empty = none
};

struct ImportedPrior {
  MapBundle bundle;
  std::vector<std::string> notes;  ///< e.g. a map that looks like mass read as existence
};

/// A bundle of the raster's first band as the prior (converted by `kind`), its grid and CRS:
/// nodata cells and cells the buffered obstacles touch become obstacles (prior 0 there); with
/// a search area, its band and polygons; the manifest records the inputs with checksums and
/// the conversion.
/// @throws InputError naming the file: no CRS or not projected in metres, existence values
///         outside [0, 1] or negative mass (with their count), no mass at all, only nodata,
///         unreadable obstacles, a search area off the map or invalid.
ImportedPrior importPrior(const PriorImport& source);

}  // namespace deroa::mapbuild
