// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/fusion.hpp"

#include <cmath>
#include <sstream>

#include "deroa/geometry/error.hpp"

namespace deroa::mapbuild {

void validateWeights(const FusionWeights& w, const std::string& source) {
  const std::pair<const char*, double> all[] = {
      {"road", w.road}, {"flatness", w.flatness}, {"shelter", w.shelter}, {"vegetation", w.vegetation}};
  double sum = 0.0;
  for (const auto& [name, value] : all) {
    if (!std::isfinite(value) || value < 0.0) {
      throw InputError(source, std::string("weights.") + name + " must be a number ≥ 0, found " +
                                   std::to_string(value));
    }
    sum += value;
  }
  if (std::abs(sum - 1.0) > 1e-6) {
    std::ostringstream msg;
    msg << "weights must sum to 1 (Eq. 2), found road " << w.road << " + flatness " << w.flatness
        << " + shelter " << w.shelter << " + vegetation " << w.vegetation << " = " << sum;
    throw InputError(source, msg.str());
  }
}

geometry::Raster<float> fuse(const Factors& f, const FusionWeights& w,
                             const geometry::Raster<std::uint8_t>& obstacle) {
  geometry::Raster<float> prior(f.road_buffer.spec());
  for (int r = 0; r < prior.rows(); ++r) {
    for (int c = 0; c < prior.cols(); ++c) {
      const double p = w.road * f.road_buffer(r, c) + w.flatness * f.flatness(r, c) +
                       w.shelter * f.shelter(r, c) + w.vegetation * f.vegetation(r, c);
      prior(r, c) = obstacle(r, c) ? 0.0f : static_cast<float>(std::min(1.0, p));
    }
  }
  return prior;
}

}  // namespace deroa::mapbuild
