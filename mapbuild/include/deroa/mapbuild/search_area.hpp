// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "deroa/geometry/polygon.hpp"
#include "deroa/geometry/raster.hpp"

namespace deroa::mapbuild {

/// The bundle band of a search area: 1 in the cells whose centre a search-area polygon covers
/// (holes excluded), 0 elsewhere. Outside, the planner enters nothing and the metrics count
/// nothing (planner/README.md "Search areas").
/// @throws InputError naming `source` when no polygon is given, or when no cell centre of the
///         grid lies inside them (the area is off the map, or thinner than a cell).
geometry::Raster<float> searchAreaBand(const geometry::GridSpec& spec,
                                       const std::vector<geometry::Polygon>& polygons,
                                       const std::string& source);

}  // namespace deroa::mapbuild
