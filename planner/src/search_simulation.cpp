// SPDX-License-Identifier: MIT
#include "deroa/planner/search_simulation.hpp"

namespace deroa::planner {

SimulatedSearch::SimulatedSearch(const PlanningMap& map, const MissionConfig& config,
                                 std::optional<std::uint64_t> sensor_seed,
                                 std::shared_ptr<const TargetMotion> motion)
    : model_(config.detection),
      sensor_rng_(sensor_seed.value_or(mixSeed(config.seed, kSensorStream))),
      motion_(motion && !motion->isStatic() ? std::move(motion) : nullptr),
      motion_rng_(mixSeed(config.seed, kTargetMotionStream)) {
  const geometry::GridSpec& spec = map.prior.spec();
  grid_cols_ = spec.cols;
  Rng rng(mixSeed(config.seed, kTargetStream));
  const int n = static_cast<int>(spec.cellCount());
  std::vector<double> w(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    const geometry::Cell c{i / spec.cols, i % spec.cols};
    w[static_cast<std::size_t>(i)] = map.obstacle(c) == 0 ? map.prior(c) : 0.0;
  }
  target_at_.assign(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < config.target_count; ++k) {
    double total = 0.0;
    for (const double v : w) {
      total += v;
    }
    if (!(total > 0.0)) {
      break;  // fewer cells with p > 0 than targets: the rest cannot be placed
    }
    const double u = uniform01(rng) * total;
    double acc = 0.0;
    int pick = -1;
    for (int i = 0; i < n; ++i) {
      if (w[static_cast<std::size_t>(i)] <= 0.0) {
        continue;
      }
      acc += w[static_cast<std::size_t>(i)];
      pick = i;
      if (u < acc) {
        break;
      }
    }
    w[static_cast<std::size_t>(pick)] = 0.0;
    TargetResult t;
    t.cell = {pick / spec.cols, pick % spec.cols};
    t.xy = geometry::cellCenter(spec, t.cell);
    outcome_.targets.push_back(t);
    target_at_[static_cast<std::size_t>(pick)] = static_cast<int>(outcome_.targets.size());
    cell_now_.push_back(pick);
  }
}

void SimulatedSearch::moveTo(double time_s) {
  const int step = motion_->stepAt(time_s);
  for (; moved_to_ < step; ++moved_to_) {
    for (std::size_t t = 0; t < cell_now_.size(); ++t) {
      int& at = cell_now_[t];
      if (at < 0) continue;
      const geometry::Cell c{at / grid_cols_, at % grid_cols_};
      const std::optional<geometry::Cell> next = motion_->move(c, moved_to_ + 1, motion_rng_);
      at = next ? next->row * grid_cols_ + next->col : -1;
    }
  }
}

bool SimulatedSearch::report(geometry::Cell /*cell*/, int cell_index, int uav_id, double time_s) {
  int target = 0;
  if (motion_) {
    moveTo(time_s);
    for (std::size_t t = 0; t < cell_now_.size() && target == 0; ++t) {
      if (cell_now_[t] == cell_index) target = static_cast<int>(t) + 1;
    }
  } else {
    target = target_at_[static_cast<std::size_t>(cell_index)];
  }
  const double draw = uniform01(sensor_rng_);
  const bool detected = target > 0 ? draw < model_.p_d : draw < model_.p_fa;
  if (detected && target > 0) {
    ++outcome_.true_detections;
    TargetResult& t = outcome_.targets[static_cast<std::size_t>(target - 1)];
    if (!t.found) {
      t.found = true;
      t.first_detection_s = time_s;
      t.found_by = uav_id;
    }
  } else if (detected) {
    ++outcome_.false_alarms;
  }
  return detected;
}

}  // namespace deroa::planner
