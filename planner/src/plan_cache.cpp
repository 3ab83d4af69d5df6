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

namespace {
/// The plan's digits (turn − lowest) read as a number in base `base`.
inline std::size_t planCode(const Turn* plan, int horizon, Turn lowest, std::size_t base) {
  std::size_t code = 0;
  for (int j = 0; j < horizon; ++j) {
    code = code * base + static_cast<std::size_t>(plan[j] - lowest);
  }
  return code;
}
}  // namespace

std::size_t PlanCache::code(const Turn* plan) const {
  // The paper's three turns with a constant base: its multiplications compile to shifts and
  // adds, which matters on the optimizers' hot path.
  if (turns_.size() == 3) {
    return planCode(plan, horizon_, turns_.lowest(), 3);
  }
  return planCode(plan, horizon_, turns_.lowest(), static_cast<std::size_t>(turns_.size()));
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
