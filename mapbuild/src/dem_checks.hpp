// SPDX-License-Identifier: MIT
// Plausibility of a DEM's values inside the region, checked once for every product made of it
// (elevation band, terrain model, slope).
#pragma once

#include <string>

#include "deroa/geometry/grid_spec.hpp"
#include "deroa/mapbuild/config.hpp"

namespace deroa::mapbuild::detail {

/// Lowest and highest ground on Earth, rounded outwards [m AMSL]: the Dead Sea shore is at
/// −430 m, Everest at 8849 m.
constexpr double kLowestGroundM = -500.0;
constexpr double kHighestGroundM = 9000.0;
/// A single-cell spike stands more than this above all its neighbours [m] ...
constexpr double kSpikeRiseM = 300.0;
/// ... and steeper than this all round [deg]: at 30–90 m cells a 300 m rise already is.
constexpr double kSpikeSlopeDeg = 70.0;

/// What checkDemValues found that the build goes on with.
struct DemCheck {
  long spikes = 0;   ///< single-cell spikes inside the region
  std::string note;  ///< about them, with the first one's place; empty without spikes
};

/// Reads the DEM's own cells inside `spec` (no resampling). Throws InputError naming the DEM
/// when any holds a value outside [kLowestGroundM, kHighestGroundM], with their count and the
/// first one's value and place (map CRS, map row and column). Counts single-cell spikes: cells
/// more than kSpikeRiseM above each of their neighbours with data and steeper than
/// kSpikeSlopeDeg towards every one.
DemCheck checkDemValues(const DemSource& dem, const geometry::GridSpec& spec);

}  // namespace deroa::mapbuild::detail
