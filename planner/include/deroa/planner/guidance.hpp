// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "deroa/geometry/grid_spec.hpp"
#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/reward.hpp"
#include "deroa/planner/world_model.hpp"

namespace deroa::planner {

/// Guidance of the planners that follow a precomputed pattern (lawnmower, search patterns):
/// breadth-first distance fields to goal cells, so that a UAV in transit routes around
/// obstacles, and the one guided step towards a goal.

/// What a distance field holds for a cell no enterable path reaches.
inline constexpr int kUnreachableCell = std::numeric_limits<int>::max();

/// Chebyshev (king-move) distance between two cells [cells].
int chebyshevCells(geometry::Cell a, geometry::Cell b);

/// Distance fields (8-connected BFS over the world's enterable cells, in steps), cached per goal
/// cell; beyond `capacity` fields the least recently used one is dropped.
class DistanceFields {
 public:
  DistanceFields(const WorldModel& world, std::size_t capacity)
      : world_(&world), capacity_(capacity) {}
  /// Steps from every cell (row-major) to `goal`; kUnreachableCell where no path leads.
  const std::vector<int>& to(geometry::Cell goal);

 private:
  struct Field {
    std::vector<int> distance;
    std::int64_t last_use = 0;
  };
  const WorldModel* world_;
  std::size_t capacity_;
  std::unordered_map<int, Field> fields_;
  std::int64_t uses_ = 0;
};

/// The turn of `turns` (in their order of preference; ties keep the earlier) that passes
/// RewardEvaluator::stepFeasible and ends closest to `goal`: by the distance field `field` when
/// given (unreachable counts 2^20 steps), then by squared distance [cells²]. With `depth` > 1 a
/// turn scores as its best continuation of up to `depth` feasible steps (ending early within a
/// cell of the goal), so that a UAV whose goal lies behind it turns the way that gets it round
/// (with ±45° a U-turn takes four steps). A step after which no step of `turns` is feasible boxes
/// the UAV in and is taken only when every feasible step is one. 0 (straight) when no turn is
/// feasible. `cols` = the map's columns (the field's rows).
Turn steerTowards(RewardEvaluator& evaluator, const Pose& pose, geometry::Cell goal,
                  const std::vector<int>* field, const TurnSet& turns, const StepTiming& timing,
                  int cols, int depth = 1);

/// Where a guided step heads: the goal cell and, to route around obstacles, its distance field
/// (nullptr: straight at it).
struct GuidedGoal {
  geometry::Cell cell;
  const std::vector<int>* field = nullptr;
};

/// The `horizon` turns of a guided plan from `pose`: each step heads for `goal_of(pose, guide)`
/// (steerTowards looking `depth` steps ahead), then `advance(guide, pose)` moves the guide on
/// from the new pose. `guide` is the planner's guide copied, so only the executed steps advance
/// the planner's own.
template <class Guide, class GoalOf, class Advance>
std::vector<Turn> guidedTurns(int horizon, Pose pose, Guide guide, RewardEvaluator& evaluator,
                              const TurnSet& turns, const StepTiming& timing, int cols, int depth,
                              GoalOf goal_of, Advance advance) {
  std::vector<Turn> out(static_cast<std::size_t>(horizon), 0);
  for (int k = 0; k < horizon; ++k) {
    const GuidedGoal goal = goal_of(pose, guide);
    const Turn best =
        steerTowards(evaluator, pose, goal.cell, goal.field, turns, timing, cols, depth);
    out[static_cast<std::size_t>(k)] = best;
    pose = stepPose(pose, best, timing);
    advance(guide, pose);
  }
  return out;
}

}  // namespace deroa::planner
