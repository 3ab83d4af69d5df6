// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "deroa/geometry/raster.hpp"
#include "deroa/mapbuild/config.hpp"

namespace deroa::mapbuild {

/// Throws InputError naming `source` unless every weight is finite and ≥ 0 and they sum to 1
/// (within 1e-6).
void validateWeights(const FusionWeights& weights, const std::string& source);

/// The factor layers of Eq. 2, each in [0,1] on the same grid.
struct Factors {
  geometry::Raster<float> road_buffer;  ///< p_rb, normalized
  geometry::Raster<float> flatness;     ///< p_s
  geometry::Raster<float> shelter;      ///< p_c
  geometry::Raster<float> vegetation;   ///< p_v
};

/// Eq. 2: p_t = ω_r·p_rb + ω_s·p_s + ω_c·p_c + ω_v·p_v, then p_t = 0 in obstacle cells.
geometry::Raster<float> fuse(const Factors& factors, const FusionWeights& weights,
                             const geometry::Raster<std::uint8_t>& obstacle);

}  // namespace deroa::mapbuild
