// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace deroa::mapbuild {

/// A synthetic region in WGS 84 / UTM 49N (EPSG:32649, where the paper's Zhengzhou region lies).
struct SynthOptions {
  std::filesystem::path out_dir;
  std::uint64_t seed = 1;
  double width_m = 118'000.0;
  double height_m = 121'000.0;
  double cell_size_m = 1000.0;  ///< written into region.yaml
};

/// Writes ordinary layer files — roads.gpkg (towns joined by highways, local street grids),
/// dem.tif (fractal relief, mountains to the west, plain to the east), landcover.tif (the class
/// codes of the Andorra sample), no_fly.geojson (an airport and a restricted circle) — and a
/// region.yaml that builds them with `deroa map build`. Same seed, same files. Returns the
/// paths written.
std::vector<std::filesystem::path> synthesizeRegion(const SynthOptions& options);

}  // namespace deroa::mapbuild
