// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "deroa/geometry/raster.hpp"
#include "deroa/mapbuild/config.hpp"

namespace deroa::mapbuild {

/// Throws InputError naming `source` unless every weight is finite and ≥ 0 and, with
/// Combine::Sum, they sum to 1 (within 1e-6).
void validateWeights(const FusionWeights& weights, const std::string& source,
                     Combine combine = Combine::Sum);

/// The factor layers, each in [0,1] on the same grid. history, last_known and prior_layer may
/// be empty when their weight is 0.
struct Factors {
  geometry::Raster<float> road_buffer;   ///< p_rb, normalized
  geometry::Raster<float> flatness;      ///< p_s
  geometry::Raster<float> shelter;       ///< p_c
  geometry::Raster<float> vegetation;    ///< p_v
  geometry::Raster<float> history{};     ///< p_h, kernel density of past tracks and sightings
  geometry::Raster<float> last_known{};  ///< p_l, distance rings around the last known position
  /// p_prior, layers.prior converted as map import does (existence as is, mass as m / max m)
  geometry::Raster<float> prior_layer{};
};

/// The prior, 0 in obstacle cells. Sum (Eq. 2): p_t = ω_r·p_rb + ω_s·p_s + ω_c·p_c + ω_v·p_v
/// + ω_h·p_h + ω_l·p_l + ω_p·p_prior. Product: p_t ∝ p_l^ω_l · p_prior^ω_p · W, where
/// W = (ω_r·p_rb + ω_s·p_s + ω_c·p_c + ω_v·p_v + ω_h·p_h) / (ω_r + ω_s + ω_c + ω_v + ω_h), or
/// 1 when those weights are all 0; a factor whose exponent is 0 is left out. The product is
/// divided by its maximum over the enterable cells (all 0 when that maximum is 0).
geometry::Raster<float> fuse(const Factors& factors, const FusionWeights& weights,
                             const geometry::Raster<std::uint8_t>& obstacle,
                             Combine combine = Combine::Sum);

}  // namespace deroa::mapbuild
