// SPDX-License-Identifier: MIT
#include "deroa/planner/deroa_planner.hpp"

#include <algorithm>

namespace deroa::planner {

DeroaPlanner::DeroaPlanner(const PlannerSetup& setup)
    : de_(setup.config->planner.horizon, setup.config->planner.de, setup.config->turns),
      seeds_(2, std::vector<Turn>(static_cast<std::size_t>(setup.config->planner.horizon), 0)) {}

nlohmann::json DeroaPlanner::budget(const MissionConfig& c) {
  const DeParams& de = c.planner.de;
  return {{"fitness_calls_per_cycle",
           static_cast<long long>(std::max(1, de.population)) * (de.generations + 1)},
          {"note", "DE: population x (generations + 1) fitness calls per UAV per cycle"}};
}

PlanChoice DeroaPlanner::plan(const PlanRequest& request, Rng& rng) {
  std::fill(seeds_[0].begin(), seeds_[0].end(), 0);
  std::fill(seeds_[1].begin(), seeds_[1].end(), 0);
  std::copy(request.previous->begin(), request.previous->end(), seeds_[1].begin());
  const double ms0 = request.reward->ms();
  TimedReward& reward = *request.reward;
  DeResult best = de_.optimize(seeds_, rng, [&](const Turn* x) { return reward(x); });
  PlanChoice out;
  out.turns = std::move(best.best);
  out.value = best.value;
  out.evaluations = best.evaluations;
  out.cache_hits = best.cache_hits;
  out.reward_ms = request.reward->ms() - ms0;
  return out;
}

}  // namespace deroa::planner
