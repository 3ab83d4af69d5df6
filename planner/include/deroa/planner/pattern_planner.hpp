// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "deroa/planner/guidance.hpp"
#include "deroa/planner/search_patterns.hpp"
#include "deroa/planner/turn_planner.hpp"

namespace deroa::planner {

/// The IAMSAR search patterns (search_patterns.hpp) as planners.
enum class SearchPattern { ExpandingSquare, Sector, CreepingLine, Rings };

/// Flies a precomputed search pattern cell by cell inside the DMPC loop (planner/README.md,
/// "Search patterns").
///
/// Set-up: the datum (patternDatumCell), the track spacing S = W / C or spacing_m (at least
/// one cell), the area (the enterable cells' bounding box); the pattern is laid out for the
/// UAVs this planner plans (PlannerSetup::uavs) and split among them, each UAV's path
/// rasterized into track cells of which those off the map, in obstacles or not reachable from
/// its start are dropped. Guidance: the goal is the next track cell; it is reached within one
/// cell (Chebyshev), or skipped when not reached within (3·d + 24) diagonal-step times, d its
/// distance when it became the goal. A goal more than two cells away is approached down its
/// breadth-first distance field (around obstacles); each step is the turn of the vehicle's
/// turn set that passes RewardEvaluator::stepFeasible and, looking as many steps ahead as a
/// U-turn takes (four with ±45°), gets closest (steerTowards). When the
/// track is done the UAV flies it again (the sector search rotated by half the angle between
/// its radials on every second pass). Makes no reward evaluations.
class PatternPlanner : public TurnPlanner {
 public:
  PatternPlanner(const PlannerSetup& setup, SearchPattern pattern);
  static nlohmann::json budget(const MissionConfig& config);
  static nlohmann::json settings(const MissionConfig& config);
  PlanChoice plan(const PlanRequest& request, Rng& rng) override;

  /// The frame the pattern was laid out in (datum, S, orientation, R, area) [grid units].
  const PatternFrame& frame() const { return frame_; }
  /// UAV `uav_index`'s (0-based) turn points of pass 0 or 1 (the repeat), before rasterizing.
  const PatternPath& path(int uav_index, int pass = 0) const {
    return uavs_[static_cast<std::size_t>(uav_index)].paths[static_cast<std::size_t>(pass)];
  }
  /// Its track cells in flight order (all enterable, on the map, reachable from its start);
  /// empty for a UAV this planner does not plan or left without a part.
  const std::vector<geometry::Cell>& track(int uav_index, int pass = 0) const {
    return uavs_[static_cast<std::size_t>(uav_index)].tracks[static_cast<std::size_t>(pass)];
  }

 private:
  struct Guide {
    std::size_t next = 0;  // index of the goal in the pass's track
    int pass = 0;
    double since_s = 0.0;   // when the goal became the goal [s]
    double budget_s = 0.0;  // time allowed to reach it [s]
    bool started = false;   // the first goal set
  };
  struct UavState {
    std::array<PatternPath, 2> paths;
    std::array<std::vector<geometry::Cell>, 2> tracks;
    // The distance field from the start while laying out (reachable cells); null afterwards.
    std::shared_ptr<const std::vector<int>> reach;
    Guide guide;
  };

  void layOut(SearchPattern pattern, const std::vector<int>& members);
  std::vector<geometry::Cell> trackCells(const PatternPath& path, const UavState& u) const;
  void setPaths(int uav, const PatternPath& pass0, const PatternPath& pass1);
  void startGoal(const UavState& u, Guide& g, const Pose& pose);
  void advance(const UavState& u, Guide& g, const Pose& pose);

  PlannerSetup setup_;
  int horizon_;
  TurnSet turns_;
  int lookahead_;  // steps each guided step looks ahead (steerTowards' depth)
  StepTiming timing_;
  PatternFrame frame_;
  std::vector<UavState> uavs_;
  DistanceFields fields_;
};

/// The registry's planner of one pattern.
template <SearchPattern kPattern>
class SearchPatternPlanner final : public PatternPlanner {
 public:
  explicit SearchPatternPlanner(const PlannerSetup& setup) : PatternPlanner(setup, kPattern) {}
};

using ExpandingSquarePlanner = SearchPatternPlanner<SearchPattern::ExpandingSquare>;
using SectorPlanner = SearchPatternPlanner<SearchPattern::Sector>;
using CreepingLinePlanner = SearchPatternPlanner<SearchPattern::CreepingLine>;
using RingsPlanner = SearchPatternPlanner<SearchPattern::Rings>;

}  // namespace deroa::planner
