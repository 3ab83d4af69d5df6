// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/fusion.hpp"

#include <cmath>
#include <sstream>

#include "deroa/geometry/error.hpp"

namespace deroa::mapbuild {

void validateWeights(const FusionWeights& w, const std::string& source) {
  const std::pair<const char*, double> all[] = {{"road", w.road},
                                                {"flatness", w.flatness},
                                                {"shelter", w.shelter},
                                                {"vegetation", w.vegetation}};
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
  cv::Mat& p = prior.mat();
  cv::addWeighted(f.road_buffer.mat(), w.road, f.flatness.mat(), w.flatness, 0.0, p);
  cv::scaleAdd(f.shelter.mat(), w.shelter, p, p);
  cv::scaleAdd(f.vegetation.mat(), w.vegetation, p, p);
  cv::min(p, 1.0, p);  // rounding only: the weights sum to 1 and the factors are in [0,1]
  p.setTo(0.0f, obstacle.mat());
  return prior;
}

}  // namespace deroa::mapbuild
