// SPDX-License-Identifier: MIT
#include <algorithm>

#include "deroa/planner/greedy_planner.hpp"

namespace deroa::planner {

namespace {
RewardParams oneStep(RewardParams p) {
  p.horizon = 1;
  return p;
}
}  // namespace

GreedyPlanner::GreedyPlanner(const PlannerSetup& setup)
    : horizon_(setup.config->planner.horizon),
      one_step_(*setup.world, *setup.tables, oneStep(setup.reward)) {}

nlohmann::json GreedyPlanner::budget(const MissionConfig& /*config*/) {
  return {{"fitness_calls_per_cycle", 3}, {"note", "GS: the 3 turns scored with the 1-step reward"}};
}

PlanChoice GreedyPlanner::plan(const PlanRequest& request, Rng& /*rng*/) {
  const auto t0 = std::chrono::steady_clock::now();
  one_step_.begin(request.pose, *request.neighbours, request.others_working);
  PlanChoice out;
  out.turns.assign(static_cast<std::size_t>(horizon_), 0);
  double best = -1e300;
  for (const Turn t : {0, -1, 1}) {
    const double v = one_step_.value(&t);
    ++out.evaluations;
    if (v > best) {
      best = v;
      out.turns[0] = t;
    }
  }
  out.value = best;
  out.reward_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace deroa::planner
