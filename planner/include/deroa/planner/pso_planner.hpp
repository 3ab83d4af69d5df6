// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "deroa/planner/plan_cache.hpp"
#include "deroa/planner/turn_planner.hpp"

namespace deroa::planner {

/// Global-best PSO over L-step plans with the same reward (Kennedy & Eberhart 1995, with the
/// Clerc–Kennedy constriction constants as defaults).
///
/// A particle is x ∈ [lowest − 0.5, highest + 0.5]^L of the mission's TurnSet ([−1.5, 1.5]^L
/// for ±45°); its plan is x rounded half away from zero (so each turn value owns an interval
/// of width 1). Velocities: v ← w·v + c1·r1·(pbest − x) + c2·r2·(gbest
/// − x), r1, r2 uniform per dimension, |v_j| ≤ 1; x ← clamp(x + v). Swarm = DE's population P,
/// iterations = DE's generations G, so both make P·(G + 1) fitness calls per planning cycle
/// (before the shared plan cache). The first two particles start at DEROA's seeds
/// ("keep straight", previous plan shifted) with zero velocity. pbest replaces on ≥ (as DE's
/// selection), gbest on >.
class PsoPlanner final : public TurnPlanner {
 public:
  explicit PsoPlanner(const PlannerSetup& setup);
  static nlohmann::json budget(const MissionConfig& config);
  static nlohmann::json settings(const MissionConfig& config);
  PlanChoice plan(const PlanRequest& request, Rng& rng) override;

 private:
  Turn decode(double x) const;

  int horizon_;
  int particles_;
  int iterations_;
  PsoParams params_;
  TurnSet turns_;
  double x_low_;
  double x_high_;
  PlanCache cache_;
  std::vector<double> x_, v_, pbest_x_;
  std::vector<double> pbest_f_;
  std::vector<Turn> decoded_;
};

}  // namespace deroa::planner
