// SPDX-License-Identifier: MIT
#include "deroa/planner/world_model.hpp"

#include <algorithm>

namespace deroa::planner {

double bayesUpdate(double p, bool detected, const DetectionModel& model) {
  const double l_h = detected ? model.p_d : 1.0 - model.p_d;    // P(obs | H)
  const double l_n = detected ? model.p_fa : 1.0 - model.p_fa;  // P(obs | ¬H)
  const double joint = l_h * p;                                 // P' of Eq. 3
  const double denominator = joint + l_n * (1.0 - p);
  if (!(denominator > 0.0)) {
    return p;
  }
  return std::clamp(joint / denominator, 0.0, 1.0);
}

WorldModel::WorldModel(const geometry::Raster<float>& prior,
                       const geometry::Raster<std::uint8_t>& obstacle, DetectionModel model)
    : spec_(prior.spec()), model_(model) {
  const auto n = static_cast<std::size_t>(spec_.cellCount());
  prior_.resize(n);
  looks_.assign(n, 0);
  seen_.assign(n, 0);
  blocked_.resize(n);
  for (int r = 0; r < spec_.rows; ++r) {
    for (int c = 0; c < spec_.cols; ++c) {
      const auto i = static_cast<std::size_t>(r * spec_.cols + c);
      prior_[i] = prior(r, c);
      blocked_[i] = obstacle(r, c) != 0 ? 1 : 0;
    }
  }
  probability_ = prior_;
}

void WorldModel::observe(geometry::Cell c, bool detected) {
  const int i = index(c);
  probability_[i] = static_cast<float>(bayesUpdate(probability_[i], detected, model_));
  ++looks_[i];
  seen_[i] = 1;
}

void WorldModel::markSeenBefore(const geometry::Raster<std::int32_t>& earlier_looks) {
  for (int r = 0; r < spec_.rows; ++r) {
    for (int c = 0; c < spec_.cols; ++c) {
      if (earlier_looks(r, c) > 0) seen_[static_cast<std::size_t>(r * spec_.cols + c)] = 1;
    }
  }
}

geometry::Raster<float> WorldModel::posterior() const {
  geometry::Raster<float> out(spec_);
  std::copy(probability_.begin(), probability_.end(), out.mat().begin());
  return out;
}

geometry::Raster<std::int32_t> WorldModel::lookCounts() const {
  geometry::Raster<std::int32_t> out(spec_);
  std::copy(looks_.begin(), looks_.end(), out.mat().begin());
  return out;
}

}  // namespace deroa::planner
