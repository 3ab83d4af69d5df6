// SPDX-License-Identifier: MIT
#include "deroa/planner/turn_planner.hpp"

#include <algorithm>

#include "deroa/planner/baselines.hpp"

namespace deroa::planner {

std::unique_ptr<TurnPlanner> makeTurnPlanner(const PlannerSetup& setup) {
  switch (setup.config->planner_kind) {
    case PlannerKind::Deroa:
      return std::make_unique<DeroaPlanner>(setup);
    case PlannerKind::Pso:
      return std::make_unique<PsoPlanner>(setup);
    case PlannerKind::Greedy:
      return std::make_unique<GreedyPlanner>(setup);
    case PlannerKind::Lawnmower:
      return std::make_unique<LawnmowerPlanner>(setup);
  }
  return std::make_unique<DeroaPlanner>(setup);
}

// ---------------------------------------------------------------------------------------------
// DEROA

DeParams deParams(const MissionConfig& c) {
  DeParams dp;
  dp.population = c.population;
  dp.generations = c.generations;
  dp.mutation_factor = c.mutation_factor;
  dp.crossover_rate = c.crossover_rate;
  dp.reset_rate = c.reset_rate;
  return dp;
}

DeroaPlanner::DeroaPlanner(const PlannerSetup& setup)
    : de_(setup.config->horizon, deParams(*setup.config)),
      seeds_(2, std::vector<Turn>(static_cast<std::size_t>(setup.config->horizon), 0)) {}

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

// ---------------------------------------------------------------------------------------------
// PlanCache (same scheme as DeOptimizer's)

PlanCache::PlanCache(int horizon) : horizon_(horizon) {
  std::int64_t space = 1;
  for (int i = 0; i < horizon_ && space <= (1 << 20); ++i) {
    space *= 3;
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
    code = code * 3 + static_cast<std::size_t>(plan[j] + 1);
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
