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

void WorldModel::setMotion(std::shared_ptr<const TargetMotion> motion, int step) {
  motion_ = motion && !motion->isStatic() ? std::move(motion) : nullptr;
  step_ = motion_ ? step : 0;
}

void predictProbabilities(const TargetMotion& motion, std::vector<float>& p, int& step, int to) {
  while (step < to) {
    motion.predict(p, ++step);
    for (float& v : p) v = std::min(v, 1.0f);
  }
}

void WorldModel::advanceTo(double t_s) {
  if (motion_) predictProbabilities(*motion_, probability_, step_, motion_->stepAt(t_s));
}

void BeliefForecast::update(const WorldModel& world, int frames, geometry::Cell center, int reach) {
  world_ = &world;
  step_ = world.step();
  const TargetMotion* motion = world.motion();
  frames_ = motion != nullptr ? std::max(0, frames) : 0;
  ahead_.resize(static_cast<std::size_t>(frames_));
  shifts_.assign(static_cast<std::size_t>(frames_) + 1, CellShift{});
  const geometry::GridSpec& spec = world.spec();
  const auto n = static_cast<std::size_t>(spec.cellCount());
  // Frame j is exact within reach + (frames − j)·(reach per step) of the centre.
  auto around = [&](int radius) {
    return CellRect{std::max(0, center.row - radius), std::max(0, center.col - radius),
                    std::min(spec.rows, center.row + radius + 1),
                    std::min(spec.cols, center.col + radius + 1)};
  };
  const CellRect near = around(reach);
  auto peakOf = [&](const float* f) {
    double peak = 0.0;
    for (int r = near.row0; r < near.row1; ++r) {
      for (int c = near.col0; c < near.col1; ++c) {
        peak = std::max(peak, static_cast<double>(f[r * spec.cols + c]));
      }
    }
    return peak;
  };
  peak_ = peakOf(world.probabilityData());
  const int per_step = motion != nullptr ? motion->reachPerStep() : 0;
  const float* from = world.probabilityData();
  for (int j = 1; j <= frames_; ++j) {
    const CellRect w = around(reach + (frames_ - j + 1) * per_step);
    std::vector<float>& f = ahead_[static_cast<std::size_t>(j - 1)];
    f.resize(n);
    for (int r = w.row0; r < w.row1; ++r) {
      std::copy(from + r * spec.cols + w.col0, from + r * spec.cols + w.col1,
                f.begin() + r * spec.cols + w.col0);
    }
    motion->predict(f, step_ + j, w);
    for (int r = w.row0; r < w.row1; ++r) {
      for (int c = w.col0; c < w.col1; ++c) {
        float& p = f[static_cast<std::size_t>(r * spec.cols + c)];
        p = std::min(p, 1.0f);
      }
    }
    peak_ = std::max(peak_, peakOf(f.data()));
    from = f.data();
    shifts_[static_cast<std::size_t>(j)] = motion->driftShift(step_, step_ + j);
  }
}

const float* BeliefForecast::frame(int j) const {
  const int k = std::clamp(j, 0, frames_);
  return k == 0 ? world_->probabilityData() : ahead_[static_cast<std::size_t>(k - 1)].data();
}

int BeliefForecast::frameAt(double t_s) const {
  if (frames_ == 0) return 0;
  return std::clamp(world_->motion()->stepAt(t_s) - step_, 0, frames_);
}

CellShift BeliefForecast::shift(int j) const {
  return shifts_[static_cast<std::size_t>(std::clamp(j, 0, frames_))];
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
