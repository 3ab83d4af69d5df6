// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "deroa/planner/de_optimizer.hpp"
#include "deroa/planner/pattern_planner.hpp"
#include "deroa/planner/turn_planner.hpp"

namespace deroa::planner {

/// DEROA's optimizer (section 3.1): DE over L-step turn plans, seeded with "keep straight" and
/// the previous plan shifted (warm start). The default `deroa` adds, for the detection objective
/// (planner.objective pos, moving targets), a third seed: the best plan of a beam search over
/// the horizon (kBeamWidth plans kept per depth, each scored with a straight tail), which DE
/// then refines — with 8 turns per step DE alone samples too little of the K^L plans.
class DeroaPlanner : public TurnPlanner {
 public:
  explicit DeroaPlanner(const PlannerSetup& setup, bool beam_seed = true);
  static nlohmann::json budget(const MissionConfig& config);
  PlanChoice plan(const PlanRequest& request, Rng& rng) override;

  static constexpr int kBeamWidth = 16;

 protected:
  /// plan() with, when `guide` is given, the guide's turns as one more seed and equal plans
  /// told apart by how many of their first turns follow the guide (kGuideTieBreak each).
  PlanChoice planTowards(const PlanRequest& request, Rng& rng, const std::vector<Turn>* guide);

  /// Far below any difference of two plans' values that matters (values are in [-2, 1]).
  static constexpr double kGuideTieBreak = 1e-9;

 private:
  std::vector<Turn> beamSeed(TimedReward& reward, std::int64_t& evaluations);

  DeOptimizer de_;
  TurnSet turns_;
  bool beam_seed_ = false;
  std::vector<std::vector<Turn>> seeds_;
};

/// DEROA guided by the expanding square (`deroa-spiral`): each cycle the square's next turns
/// (PatternPlanner, its guide following where the UAV actually flies) are one more seed, and of
/// equally good plans the one following the square longest is flown. So DEROA flies the spiral
/// wherever nothing nearby pays more over its horizon, and leaves it for what does.
class SpiralDeroaPlanner final : public DeroaPlanner {
 public:
  explicit SpiralDeroaPlanner(const PlannerSetup& setup)
      : DeroaPlanner(setup), spiral_(setup, SearchPattern::ExpandingSquare) {}
  static nlohmann::json settings(const MissionConfig& config) {
    return PatternPlanner::settings(config);
  }
  PlanChoice plan(const PlanRequest& request, Rng& rng) override;

 private:
  PatternPlanner spiral_;
};

/// The paper's DEROA: DE only, whatever the objective.
class DeroaPaperPlanner final : public DeroaPlanner {
 public:
  explicit DeroaPaperPlanner(const PlannerSetup& setup) : DeroaPlanner(setup, false) {}
  static nlohmann::json budget(const MissionConfig& config);
};

}  // namespace deroa::planner
