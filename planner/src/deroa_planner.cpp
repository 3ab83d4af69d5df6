// SPDX-License-Identifier: MIT
#include "deroa/planner/deroa_planner.hpp"

#include <algorithm>

namespace deroa::planner {

DeroaPlanner::DeroaPlanner(const PlannerSetup& setup, bool beam_seed)
    : de_(setup.config->planner.horizon, setup.config->planner.de, setup.config->turns),
      turns_(setup.config->turns),
      beam_seed_(beam_seed && setup.reward.detection_objective),
      seeds_(beam_seed_ ? 3 : 2,
             std::vector<Turn>(static_cast<std::size_t>(setup.config->planner.horizon), 0)) {}

nlohmann::json DeroaPaperPlanner::budget(const MissionConfig& c) {
  const DeParams& de = c.planner.de;
  return {{"fitness_calls_per_cycle",
           static_cast<long long>(std::max(1, de.population)) * (de.generations + 1)},
          {"note", "DE: population x (generations + 1) fitness calls per UAV per cycle"}};
}

nlohmann::json DeroaPlanner::budget(const MissionConfig& c) {
  nlohmann::json j = DeroaPaperPlanner::budget(c);
  if (planningObjective(c) == Objective::Pos) {
    const long long beam = static_cast<long long>(c.planner.horizon) * kBeamWidth * c.turns.size();
    j["fitness_calls_per_cycle"] = j["fitness_calls_per_cycle"].get<long long>() + beam;
    j["note"] = "DE: population x (generations + 1) fitness calls per UAV per cycle, plus L x " +
                std::to_string(kBeamWidth) +
                " x turns per step for the beam-search seed (detection objective)";
  }
  return j;
}

namespace {

PlanChoice choice(DeResult best, std::int64_t seed_evaluations, double reward_ms) {
  PlanChoice out;
  out.turns = std::move(best.best);
  out.value = best.value;
  out.evaluations = static_cast<int>(best.evaluations + seed_evaluations);
  out.cache_hits = best.cache_hits;
  out.reward_ms = reward_ms;
  return out;
}

}  // namespace

/// Depth by depth, every kept prefix extended by every turn and scored as a whole plan with a
/// straight tail; the kBeamWidth best prefixes (ties: the order tried) go on.
std::vector<Turn> DeroaPlanner::beamSeed(TimedReward& reward, std::int64_t& evaluations) {
  const std::size_t horizon = seeds_[0].size();
  struct Scored {
    std::vector<Turn> plan;
    double value = 0.0;
  };
  std::vector<Scored> frontier{{std::vector<Turn>(horizon, 0), 0.0}};
  std::vector<Scored> next;
  for (std::size_t depth = 0; depth < horizon; ++depth) {
    next.clear();
    for (const Scored& s : frontier) {
      for (const Turn t : turns_) {
        Scored c{s.plan, 0.0};
        c.plan[depth] = t;
        c.value = reward(c.plan.data());
        ++evaluations;
        next.push_back(std::move(c));
      }
    }
    std::stable_sort(next.begin(), next.end(),
                     [](const Scored& a, const Scored& b) { return a.value > b.value; });
    if (next.size() > static_cast<std::size_t>(kBeamWidth)) next.resize(kBeamWidth);
    frontier.swap(next);
  }
  return frontier.front().plan;
}

PlanChoice DeroaPlanner::plan(const PlanRequest& request, Rng& rng) {
  return planTowards(request, rng, nullptr);
}

PlanChoice DeroaPlanner::planTowards(const PlanRequest& request, Rng& rng,
                                     const std::vector<Turn>* guide) {
  const std::size_t fixed_seeds = beam_seed_ ? 3 : 2;
  seeds_.resize(fixed_seeds + (guide != nullptr ? 1 : 0), std::vector<Turn>(seeds_[0].size(), 0));
  std::fill(seeds_[0].begin(), seeds_[0].end(), 0);
  std::fill(seeds_[1].begin(), seeds_[1].end(), 0);
  std::copy(request.previous->begin(), request.previous->end(), seeds_[1].begin());
  const double ms0 = request.reward->ms();
  TimedReward& reward = *request.reward;
  std::int64_t seed_evaluations = 0;
  if (beam_seed_) seeds_[2] = beamSeed(reward, seed_evaluations);
  if (guide == nullptr) {
    DeResult best = de_.optimize(seeds_, rng, [&](const Turn* x) { return reward(x); });
    return choice(std::move(best), seed_evaluations, request.reward->ms() - ms0);
  }
  seeds_.back() = *guide;
  const std::size_t horizon = guide->size();
  DeResult best = de_.optimize(seeds_, rng, [&](const Turn* x) {
    std::size_t follows = 0;
    while (follows < horizon && x[follows] == (*guide)[follows]) ++follows;
    return reward(x) + kGuideTieBreak * static_cast<double>(follows);
  });
  return choice(std::move(best), seed_evaluations, request.reward->ms() - ms0);
}

PlanChoice SpiralDeroaPlanner::plan(const PlanRequest& request, Rng& rng) {
  const PlanChoice spiral = spiral_.plan(request, rng);
  return planTowards(request, rng, &spiral.turns);
}

}  // namespace deroa::planner
