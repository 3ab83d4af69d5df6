// SPDX-License-Identifier: MIT
#include <algorithm>
#include <string>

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
      turns_(setup.config->turns),
      timing_(stepTiming(*setup.config, setup.world->spec())),
      one_step_(*setup.world, *setup.tables, oneStep(setup.reward)) {}

nlohmann::json GreedyPlanner::budget(const MissionConfig& config) {
  const int turns = config.turns.size();
  return {{"fitness_calls_per_cycle", turns},
          {"note", "GS: the " + std::to_string(turns) + " turns scored with the 1-step reward"}};
}

PlanChoice GreedyPlanner::plan(const PlanRequest& request, Rng& /*rng*/) {
  const auto t0 = std::chrono::steady_clock::now();
  one_step_.begin(request.pose, *request.neighbours, request.others_working, request.share);
  PlanChoice out;
  out.turns.assign(static_cast<std::size_t>(horizon_), 0);
  // A step after which no step is feasible would box the UAV in: it is taken only when every
  // step is one (ties prefer straight, then left).
  double best = -1e300;
  bool best_opens = false;
  for (const Turn t : turns_) {
    const double v = one_step_.value(&t);
    ++out.evaluations;
    const Pose next = stepPose(request.pose, t, timing_);
    const bool opens = std::any_of(turns_.begin(), turns_.end(),
                                   [&](Turn t2) { return one_step_.stepFeasible(next, t2); });
    if ((opens && !best_opens) || (opens == best_opens && v > best)) {
      best = v;
      best_opens = opens;
      out.turns[0] = t;
    }
  }
  out.value = best;
  out.reward_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace deroa::planner
