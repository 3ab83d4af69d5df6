// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "deroa/mapbuild/bundle.hpp"
#include "deroa/mapbuild/config.hpp"
#include "deroa/mapbuild/preview.hpp"
#include "deroa/mapbuild/road_buffer.hpp"

namespace deroa::mapbuild {

/// Called as each stage of the build starts: its name ("roads and their buffer", "slope", ...),
/// how many stages are done and how many the region needs.
using ProgressCallback = std::function<void(const std::string& stage, int done, int total)>;

struct BuiltMap {
  MapBundle bundle;
  PreviewMarks marks;              ///< roads, history and the last known position, for the preview
  std::vector<std::string> notes;  ///< things the user should know (dropped factors, fills)
};

/// The grid a region config describes (CRS checked projected and metric, extent snapped
/// outward to whole cells). Throws InputError for a bad CRS, extent or size.
geometry::GridSpec regionGrid(const RegionConfig& cfg);

/// Estimated peak memory of building this grid [bytes]: about 37 B per cell were measured on
/// 10⁸ cells (six bands, factors in flight, the preview), plus the road mask and FFT passes on
/// the grid grown by the halo.
double estimatedBuildBytes(const geometry::GridSpec& spec, int halo_cells);

/// Stage 1 of DESIGN.md: reads every layer, builds the factors, fuses them (Eq. 1–2) and
/// applies the obstacle mask. Throws InputError on bad input, before writing anything.
BuiltMap buildMap(const RegionConfig& cfg, const ProgressCallback& progress = {});

/// Per-band min/max/mean, share of enterable cells with prior > 0.6, obstacle share.
nlohmann::json bundleStatistics(const geometry::LayeredGrid& layers);

}  // namespace deroa::mapbuild
