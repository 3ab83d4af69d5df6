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

Turn steerTowards(RewardEvaluator& evaluator, const Pose& pose, geometry::Cell goal,
                  const std::vector<int>* field, const TurnSet& turns, const StepTiming& timing,
                  int cols) {
  Turn best = 0;
  long long best_score = std::numeric_limits<long long>::max();
  for (const Turn t : turns) {
    if (!evaluator.stepFeasible(pose, t)) {
      continue;
    }
    const Pose next = stepPose(pose, t, timing);
    const long long dr = next.cell.row - goal.row;
    const long long dc = next.cell.col - goal.col;
    long long score = dr * dr + dc * dc;  // squared distance [cells²]
    if (field != nullptr) {
      const int d = (*field)[static_cast<std::size_t>(next.cell.row * cols + next.cell.col)];
      score += static_cast<long long>(d == kUnreachableCell ? 1 << 20 : d) * 1000000LL;
    }
    // A step after which no step is feasible boxes the UAV in: taken only when nothing else
    // is feasible. (A UAV entering its sweep facing the wrong way keeps flying away from the
    // goal, which moves with it; without this it flew straight into the map edge, where all
    // three moves leave the map, and stopped there. Now it turns along the edge and back.)
    const bool dead_end = std::none_of(turns.begin(), turns.end(),
                                       [&](Turn t2) { return evaluator.stepFeasible(next, t2); });
    if (dead_end) {
      score += kDeadEnd;
    }
    if (score < best_score) {
      best_score = score;
      best = t;
    }
  }
  return best;
}

}  // namespace deroa::planner
