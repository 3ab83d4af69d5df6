// SPDX-License-Identifier: MIT
#include "deroa/planner/guidance.hpp"

#include <algorithm>
#include <cstdlib>

namespace deroa::planner {

namespace {
constexpr long long kDeadEnd = 1LL << 60;  // above every distance score (≤ 2^20·10^6 + cells²)
}  // namespace

int chebyshevCells(geometry::Cell a, geometry::Cell b) {
  return std::max(std::abs(a.row - b.row), std::abs(a.col - b.col));
}

const std::vector<int>& DistanceFields::to(geometry::Cell goal) {
  const geometry::GridSpec& spec = world_->spec();
  const int key = goal.row * spec.cols + goal.col;
  ++uses_;
  const auto cached = fields_.find(key);
  if (cached != fields_.end()) {
    cached->second.last_use = uses_;
    return cached->second.distance;
  }
  if (fields_.size() >= capacity_) {
    const auto oldest = std::min_element(
        fields_.begin(), fields_.end(),
        [](const auto& a, const auto& b) { return a.second.last_use < b.second.last_use; });
    fields_.erase(oldest);
  }
  std::vector<int> d(static_cast<std::size_t>(spec.cellCount()), kUnreachableCell);
  std::vector<int> queue;  // breadth-first order; the front is queue[head]
  queue.reserve(d.size());
  d[static_cast<std::size_t>(key)] = 0;
  queue.push_back(key);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    const int r = i / spec.cols;
    const int c = i % spec.cols;
    for (int h = 0; h < kHeadingCount; ++h) {
      const geometry::Cell nb{r + kHeadingDRow[h], c + kHeadingDCol[h]};
      if (!world_->enterable(nb)) {
        continue;
      }
      const int j = nb.row * spec.cols + nb.col;
      if (d[static_cast<std::size_t>(j)] == kUnreachableCell) {
        d[static_cast<std::size_t>(j)] = d[static_cast<std::size_t>(i)] + 1;
        queue.push_back(j);
      }
    }
  }
  Field& field = fields_[key];
  field.distance = std::move(d);
  field.last_use = uses_;
  return field.distance;
}

namespace {

/// The scores of steerTowards: lower is better.
struct Steering {
  RewardEvaluator* evaluator;
  geometry::Cell goal;
  const std::vector<int>* field;
  const TurnSet* turns;
  const StepTiming* timing;
  int cols;

  /// How far `p` is from the goal: its distance field's steps (unreachable 2^20), then the
  /// squared distance [cells²].
  long long distance(const Pose& p) const {
    const long long dr = p.cell.row - goal.row;
    const long long dc = p.cell.col - goal.col;
    long long score = dr * dr + dc * dc;
    if (field != nullptr) {
      const int d = (*field)[static_cast<std::size_t>(p.cell.row * cols + p.cell.col)];
      score += static_cast<long long>(d == kUnreachableCell ? 1 << 20 : d) * 1000000LL;
    }
    return score;
  }

  bool opens(const Pose& p) const {
    return std::any_of(turns->begin(), turns->end(),
                       [&](Turn t) { return evaluator->stepFeasible(p, t); });
  }

  /// The score of the feasible step `turn` from `pose` looking `depth` steps ahead: the best
  /// continuation's, or where it ends (within a cell of the goal, or at depth 1). A step after
  /// which no step is feasible boxes the UAV in: taken only when nothing else is feasible. (A
  /// UAV entering its sweep facing the wrong way keeps flying away from the goal, which moves
  /// with it; without this it flew straight into the map edge, where all three moves leave the
  /// map, and stopped there. Now it turns along the edge and back.)
  long long score(const Pose& pose, Turn turn, int depth) const {
    const Pose next = stepPose(pose, turn, *timing);
    if (depth <= 1 || chebyshevCells(next.cell, goal) <= 1) {
      return distance(next) + (opens(next) ? 0 : kDeadEnd);
    }
    long long best = std::numeric_limits<long long>::max();
    for (const Turn t : *turns) {
      if (evaluator->stepFeasible(next, t)) best = std::min(best, score(next, t, depth - 1));
    }
    return best == std::numeric_limits<long long>::max() ? distance(next) + kDeadEnd : best;
  }
};

}  // namespace

Turn steerTowards(RewardEvaluator& evaluator, const Pose& pose, geometry::Cell goal,
                  const std::vector<int>* field, const TurnSet& turns, const StepTiming& timing,
                  int cols, int depth) {
  const Steering steering{&evaluator, goal, field, &turns, &timing, cols};
  Turn best = 0;
  long long best_score = std::numeric_limits<long long>::max();
  for (const Turn t : turns) {
    if (!evaluator.stepFeasible(pose, t)) {
      continue;
    }
    const long long score = steering.score(pose, t, depth);
    if (score < best_score) {
      best_score = score;
      best = t;
    }
  }
  return best;
}

}  // namespace deroa::planner
