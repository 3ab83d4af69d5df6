// SPDX-License-Identifier: MIT
#include "deroa/planner/plan_cache.hpp"

#include <algorithm>

namespace deroa::planner {

PlanCache::PlanCache(int horizon, TurnSet turns) : horizon_(horizon), turns_(turns) {
  std::int64_t space = 1;
  for (int i = 0; i < horizon_ && space <= (1 << 20); ++i) {
    space *= turns_.size();
  }
  if (space <= (1 << 20)) {
    stamp_.assign(static_cast<std::size_t>(space), 0U);
    value_.assign(static_cast<std::size_t>(space), 0.0);
  }
}

void PlanCache::nextCall() {
  ++epoch_;
  if (epoch_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0U);
    epoch_ = 1;
  }
}

std::size_t PlanCache::code(const Turn* plan) const {
  std::size_t code = 0;
  for (int j = 0; j < horizon_; ++j) {
    code = code * static_cast<std::size_t>(turns_.size()) + turns_.digit(plan[j]);
  }
  return code;
}

bool PlanCache::lookup(std::size_t code, double& value) const {
  if (stamp_.empty() || stamp_[code] != epoch_) {
    return false;
  }
  value = value_[code];
  return true;
}

void PlanCache::store(std::size_t code, double value) {
  if (!stamp_.empty()) {
    stamp_[code] = epoch_;
    value_[code] = value;
  }
}

}  // namespace deroa::planner
