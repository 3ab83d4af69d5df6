// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/mission_result.hpp"
#include "deroa/planner/reward.hpp"
#include "deroa/planner/rng.hpp"
#include "deroa/planner/sensor.hpp"
#include "deroa/planner/world_model.hpp"

namespace deroa::planner {

/// The reward of section 3.4 as the optimizers see it: RewardEvaluator::value, timed and
/// counted. Every call is one reward evaluation (cache hits are counted by the caller).
///
/// The time is sampled: every kTimedEvery-th call is timed and counts kTimedEvery times, because
/// two clock reads cost about a tenth of an evaluation. ms() is thus an estimate whose error
/// averages out over the thousands of calls of a mission; keep one TimedReward for the whole
/// mission so that planners with few calls per cycle are sampled too.
class TimedReward {
 public:
  static constexpr int kTimedEvery = 16;

  explicit TimedReward(RewardEvaluator& evaluator) : evaluator_(evaluator) {}
  double operator()(const Turn* plan) {
    if (++calls_ % kTimedEvery != 0) {
      return evaluator_.value(plan);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const double v = evaluator_.value(plan);
    ms_ += kTimedEvery *
           std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return v;
  }
  RewardEvaluator& evaluator() { return evaluator_; }
  double ms() const { return ms_; }

 private:
  RewardEvaluator& evaluator_;
  std::int64_t calls_ = 0;
  double ms_ = 0.0;
};

/// One planning call of one UAV inside the DMPC loop. The shared `reward` has already been
/// begun for this UAV, its pose, its neighbours' shared plans (RewardEvaluator::begin).
struct PlanRequest {
  int uav_index = 0;  ///< 0-based (UAV id − 1)
  Pose pose;
  const std::vector<Turn>* previous = nullptr;  ///< the rest of the last plan, L turns
  const std::vector<const NeighbourPlan*>* neighbours = nullptr;
  bool others_working = false;
  TimedReward* reward = nullptr;
  AllocationView share;  ///< the UAV's share, when the planner is cooperative
};

/// What a planner chose: L turns (only the first steps_per_cycle are flown; the rest is shared
/// with the neighbours as intent) and how much work it took.
struct PlanChoice {
  std::vector<Turn> turns;
  double value = 0.0;      ///< the planner's own score of `turns` (reward, or 0 for lawnmower)
  int evaluations = 0;     ///< reward evaluations actually made
  int cache_hits = 0;      ///< plans whose value came from the cache
  double reward_ms = 0.0;  ///< time inside reward evaluations [ms]
};

/// Fixed inputs every planner may use, valid for the whole mission.
struct PlannerSetup {
  const PlanningMap* map = nullptr;
  const WorldModel* world = nullptr;
  const FootprintTables* tables = nullptr;
  const MissionConfig* config = nullptr;
  RewardParams reward;                 ///< the L-step reward's parameters
  std::vector<geometry::Cell> starts;  ///< start cells, index = UAV id − 1
  /// The UAVs (0-based) this planner plans for: its group's (fleet.groups); empty = all.
  std::vector<int> uavs;
  double duration_s = 0.0;  ///< mission time T [s]
};

/// The per-UAV optimizer behind the shared DMPC loop (OMPL-style: one interface, several
/// planners). The loop owns everything else — neighbour selection, the shared reward and its
/// constraint S1, execution with per-step re-checks, sensing, Bayes updates and metrics — so
/// planners differ only in how they pick turns. Implementations are deterministic given the
/// rng state; they may keep per-UAV state between calls (the lawnmower does).
///
/// A planner also states, as static members the registry (planner_registry.hpp) collects:
/// `budget(config)`, its reward evaluations per UAV per planning cycle for metrics.json, and
/// `settings(config)`, its own parameters as scenario keys (none by default).
class TurnPlanner {
 public:
  virtual ~TurnPlanner() = default;
  virtual PlanChoice plan(const PlanRequest& request, Rng& rng) = 0;

  static nlohmann::json settings(const MissionConfig& /*config*/) {
    return nlohmann::json::object();
  }
};

}  // namespace deroa::planner
