// SPDX-License-Identifier: MIT
// The planners behind TurnPlanner: DEROA (DE) and the baselines of the paper's section 4
// (PSO, the greedy strategy GS) plus the "traditional scan" (boustrophedon lawnmower).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "deroa/planner/de_optimizer.hpp"
#include "deroa/planner/turn_planner.hpp"

namespace deroa::planner {

/// The DE settings of a mission (population, generations, F, CR, reset rate).
DeParams deParams(const MissionConfig& config);

/// DEROA's optimizer (section 3.1): DE over L-step turn plans, seeded with "keep straight" and
/// the previous plan shifted (warm start). Exactly the pre-interface behaviour.
class DeroaPlanner final : public TurnPlanner {
 public:
  explicit DeroaPlanner(const PlannerSetup& setup);
  PlannerKind kind() const override { return PlannerKind::Deroa; }
  PlanChoice plan(const PlanRequest& request, Rng& rng) override;

 private:
  DeOptimizer de_;
  std::vector<std::vector<Turn>> seeds_;
};

/// Base-3 plan cache (the one DeOptimizer uses): a value per plan code, valid for one planning
/// call (epoch). Disabled when 3^L > 2^20.
class PlanCache {
 public:
  explicit PlanCache(int horizon);
  void nextCall();
  bool enabled() const { return !stamp_.empty(); }
  std::size_t code(const Turn* plan) const;
  bool lookup(std::size_t code, double& value) const;
  void store(std::size_t code, double value);

 private:
  int horizon_;
  std::vector<std::uint32_t> stamp_;
  std::vector<double> value_;
  std::uint32_t epoch_ = 0;
};

/// Global-best PSO over L-step plans with the same reward (Kennedy & Eberhart 1995, with the
/// Clerc–Kennedy constriction constants as defaults).
///
/// A particle is x ∈ [−1.5, 1.5]^L; its plan is x rounded half away from zero (so each turn
/// value owns an interval of width 1). Velocities: v ← w·v + c1·r1·(pbest − x) + c2·r2·(gbest
/// − x), r1, r2 uniform per dimension, |v_j| ≤ 1; x ← clamp(x + v). Swarm = DE's population P,
/// iterations = DE's generations G, so both make P·(G + 1) fitness calls per planning cycle
/// (before the shared base-3 cache). The first two particles start at DEROA's seeds
/// ("keep straight", previous plan shifted) with zero velocity. pbest replaces on ≥ (as DE's
/// selection), gbest on >.
class PsoPlanner final : public TurnPlanner {
 public:
  explicit PsoPlanner(const PlannerSetup& setup);
  PlannerKind kind() const override { return PlannerKind::Pso; }
  PlanChoice plan(const PlanRequest& request, Rng& rng) override;

 private:
  int horizon_;
  int particles_;
  int iterations_;
  PsoParams params_;
  PlanCache cache_;
  std::vector<double> x_, v_, pbest_x_;
  std::vector<double> pbest_f_;
  std::vector<Turn> decoded_;
};

/// The greedy strategy (GS): each step, the admissible turn with the best immediate reward —
/// the same reward (S1–S4, weights of Eq. 6–7) evaluated with horizon L = 1. Ties prefer
/// straight, then left. The shared intent is that turn followed by straight flight.
class GreedyPlanner final : public TurnPlanner {
 public:
  explicit GreedyPlanner(const PlannerSetup& setup);
  PlannerKind kind() const override { return PlannerKind::Greedy; }
  PlanChoice plan(const PlanRequest& request, Rng& rng) override;

 private:
  int horizon_;
  RewardEvaluator one_step_;
};

/// One straight sweep of the lawnmower: column `col`, from row `from` to row `to` (inclusive,
/// all enterable).
struct SweepSegment {
  int col = 0;
  int from = 0;
  int to = 0;
};

/// The boustrophedon ("lawnmower", "traditional scan") baseline.
///
/// Area split: vertical strips of consecutive columns holding about equal numbers of enterable
/// cells, assigned to the UAVs in order of start column. In its strip a UAV sweeps columns
/// spaced by the swath (2·semi-minor / cell, at least 1), the first half a swath in from the
/// strip edge, alternating north/south, starting at the end nearer to its start. Each column
/// is cut into maximal runs of enterable cells (obstacles are skipped and the sweep re-enters
/// below them) that are at least half a swath from the map's top/bottom edge rows.
/// Guidance with ±45° per step: towards a segment's entry along a breadth-first distance field
/// over enterable cells (so it routes around obstacles), then along the segment with a
/// look-ahead point 3 cells ahead on the sweep column; a U-turn thus takes several steps. Among
/// the turns that pass RewardEvaluator::stepFeasible (map, obstacles, d_1 at equal times) it
/// picks the one closest to the guidance target. After the last segment the pattern is flown
/// again in reverse order. Makes no reward evaluations.
class LawnmowerPlanner final : public TurnPlanner {
 public:
  explicit LawnmowerPlanner(const PlannerSetup& setup);
  PlannerKind kind() const override { return PlannerKind::Lawnmower; }
  PlanChoice plan(const PlanRequest& request, Rng& rng) override;

  /// The sweep segments of UAV `uav_index` (0-based), in flight order.
  const std::vector<SweepSegment>& segments(int uav_index) const {
    return uavs_[static_cast<std::size_t>(uav_index)].segments;
  }
  /// First and one-past-last column of UAV `uav_index`'s strip.
  std::pair<int, int> strip(int uav_index) const {
    const auto& u = uavs_[static_cast<std::size_t>(uav_index)];
    return {u.col_begin, u.col_end};
  }

 private:
  struct Guide {
    int segment = 0;
    int pass = 0;           // odd: the pattern flown in reverse
    bool sweeping = false;  // false: transit to the segment's entry
    double phase_start_s = 0.0;
    double budget_s = 0.0;  // time allowed in this phase before the segment is skipped [s]
  };
  struct UavState {
    int col_begin = 0;
    int col_end = 0;
    std::vector<SweepSegment> segments;
    Guide guide;
    bool started = false;
  };

  static SweepSegment segmentOf(const UavState& u, const Guide& g);
  void advance(UavState& u, Guide& g, const Pose& pose);
  void startPhase(UavState& u, Guide& g, const Pose& pose);
  geometry::Cell target(const UavState& u, const Guide& g, const Pose& pose) const;
  const std::vector<int>& distanceTo(geometry::Cell c);

  PlannerSetup setup_;
  int horizon_;
  int lookahead_ = 3;
  std::vector<UavState> uavs_;
  // Distance fields (8-connected BFS over enterable cells), cached per target cell.
  std::vector<std::pair<int, std::vector<int>>> fields_;
};

}  // namespace deroa::planner
