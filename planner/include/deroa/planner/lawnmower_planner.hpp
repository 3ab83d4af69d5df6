// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "deroa/planner/guidance.hpp"
#include "deroa/planner/turn_planner.hpp"

namespace deroa::planner {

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
/// again in reverse order. Makes no reward evaluations. It turns ±45° per step also when
/// fleet.max_turn_deg allows more.
class LawnmowerPlanner final : public TurnPlanner {
 public:
  explicit LawnmowerPlanner(const PlannerSetup& setup);
  static nlohmann::json budget(const MissionConfig& config);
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

  PlannerSetup setup_;
  int horizon_;
  int lookahead_ = 3;
  std::vector<UavState> uavs_;
  // Distance fields to the sweeps' entries, cached. Every UAV in transit uses the field of its
  // own goal on every planning call, so the cache holds two per UAV (its goal and the next one
  // its look-ahead reaches), at least 65.
  DistanceFields fields_;
};

}  // namespace deroa::planner
