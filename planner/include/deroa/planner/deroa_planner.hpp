// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "deroa/planner/de_optimizer.hpp"
#include "deroa/planner/turn_planner.hpp"

namespace deroa::planner {

/// DEROA's optimizer (section 3.1): DE over L-step turn plans, seeded with "keep straight" and
/// the previous plan shifted (warm start).
class DeroaPlanner final : public TurnPlanner {
 public:
  explicit DeroaPlanner(const PlannerSetup& setup);
  static nlohmann::json budget(const MissionConfig& config);
  PlanChoice plan(const PlanRequest& request, Rng& rng) override;

 private:
  DeOptimizer de_;
  std::vector<std::vector<Turn>> seeds_;
};

}  // namespace deroa::planner
