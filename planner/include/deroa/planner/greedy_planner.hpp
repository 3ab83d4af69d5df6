// SPDX-License-Identifier: MIT
#pragma once

#include "deroa/planner/reward.hpp"
#include "deroa/planner/turn_planner.hpp"

namespace deroa::planner {

/// The greedy strategy (GS): each step, the admissible turn with the best immediate reward —
/// the same reward (S1–S4, weights of Eq. 6–7) evaluated with horizon L = 1. Ties prefer
/// straight, then left. A turn after which no step is feasible (a dead end at the map edge, an
/// obstacle or a neighbour) is taken only when every turn is one, so GS does not box itself
/// in. The shared intent is that turn followed by straight flight. With larger turns
/// (fleet.max_turn_deg) ties prefer the smaller turn, left first (TurnSet's order).
class GreedyPlanner final : public TurnPlanner {
 public:
  explicit GreedyPlanner(const PlannerSetup& setup);
  static nlohmann::json budget(const MissionConfig& config);
  PlanChoice plan(const PlanRequest& request, Rng& rng) override;

 private:
  int horizon_;
  TurnSet turns_;
  StepTiming timing_;
  RewardEvaluator one_step_;
};

}  // namespace deroa::planner
