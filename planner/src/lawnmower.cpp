// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>

#include "deroa/planner/lawnmower_planner.hpp"

namespace deroa::planner {

namespace {
constexpr int kUnreachable = std::numeric_limits<int>::max();
constexpr long long kDeadEnd = 1LL << 60;  // above every distance score (≤ 2^20·10^6 + cells²)

int chebyshev(geometry::Cell a, geometry::Cell b) {
  return std::max(std::abs(a.row - b.row), std::abs(a.col - b.col));
}
}  // namespace

nlohmann::json LawnmowerPlanner::budget(const MissionConfig& /*config*/) {
  return {{"fitness_calls_per_cycle", 0}, {"note", "boustrophedon strips; no reward evaluations"}};
}

LawnmowerPlanner::LawnmowerPlanner(const PlannerSetup& setup)
    : setup_(setup),
      horizon_(setup.config->planner.horizon),
      field_capacity_(
          std::max<std::size_t>(65, 2 * static_cast<std::size_t>(setup.config->uav_count))) {
  const geometry::GridSpec& spec = setup.map->prior.spec();
  const auto& obstacle = setup.map->obstacle;
  const int rows = spec.rows;
  const int cols = spec.cols;
  const int n = setup.config->uav_count;
  const int swath = std::max(
      1, static_cast<int>(std::floor(2.0 * setup.tables->shape().semi_minor_m / spec.cell_size)));
  const int half = swath / 2;

  // Strips of about equal enterable-cell counts.
  std::vector<long long> per_col(static_cast<std::size_t>(cols), 0);
  long long total = 0;
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) {
      per_col[static_cast<std::size_t>(c)] += obstacle(r, c) == 0 ? 1 : 0;
    }
    total += per_col[static_cast<std::size_t>(c)];
  }
  std::vector<int> bounds{0};
  long long acc = 0;
  for (int c = 0; c < cols && static_cast<int>(bounds.size()) < n; ++c) {
    acc += per_col[static_cast<std::size_t>(c)];
    const long long goal = total * static_cast<long long>(bounds.size()) / n;
    if (acc >= goal && c + 1 > bounds.back()) {
      bounds.push_back(c + 1);
    }
  }
  while (static_cast<int>(bounds.size()) < n) {
    bounds.push_back(std::min(cols, bounds.back() + 1));
  }
  bounds.push_back(cols);

  // UAVs in order of start column take the strips from west to east.
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return setup.starts[static_cast<std::size_t>(a)].col <
           setup.starts[static_cast<std::size_t>(b)].col;
  });
  uavs_.resize(static_cast<std::size_t>(n));
  const int row_lo = std::min(half, (rows - 1) / 2);
  const int row_hi = std::max(row_lo, rows - 1 - half);
  for (int k = 0; k < n; ++k) {
    UavState& u = uavs_[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])];
    u.col_begin = bounds[static_cast<std::size_t>(k)];
    u.col_end = std::max(u.col_begin, bounds[static_cast<std::size_t>(k) + 1]);
    const int width = u.col_end - u.col_begin;
    if (width <= 0) {
      continue;
    }
    std::vector<int> lines;
    for (int c = u.col_begin + std::min(half, (width - 1) / 2); c < u.col_end; c += swath) {
      lines.push_back(c);
    }
    if (lines.back() + half < u.col_end - 1) {
      lines.push_back(std::max(lines.back() + 1, u.col_end - 1 - half));
    }
    const geometry::Cell start = setup.starts[static_cast<std::size_t>(order[k])];
    // Start from the strip end (west/east) and the map end (north/south) nearer the start.
    if (std::abs(start.col - lines.back()) < std::abs(start.col - lines.front())) {
      std::reverse(lines.begin(), lines.end());
    }
    bool south = std::abs(start.row - row_lo) <= std::abs(start.row - row_hi);
    for (const int c : lines) {
      std::vector<SweepSegment> runs;
      int r = row_lo;
      while (r <= row_hi) {
        while (r <= row_hi && obstacle(r, c) != 0) {
          ++r;
        }
        if (r > row_hi) {
          break;
        }
        const int a = r;
        while (r <= row_hi && obstacle(r, c) == 0) {
          ++r;
        }
        runs.push_back({c, a, r - 1});
      }
      if (!south) {
        std::reverse(runs.begin(), runs.end());
        for (auto& s : runs) {
          std::swap(s.from, s.to);
        }
      }
      u.segments.insert(u.segments.end(), runs.begin(), runs.end());
      south = !south;
    }
  }
}

const std::vector<int>& LawnmowerPlanner::distanceTo(geometry::Cell goal) {
  const geometry::GridSpec& spec = setup_.map->prior.spec();
  const int key = goal.row * spec.cols + goal.col;
  ++field_uses_;
  const auto cached = fields_.find(key);
  if (cached != fields_.end()) {
    cached->second.last_use = field_uses_;
    return cached->second.distance;
  }
  if (fields_.size() >= field_capacity_) {
    const auto oldest = std::min_element(
        fields_.begin(), fields_.end(),
        [](const auto& a, const auto& b) { return a.second.last_use < b.second.last_use; });
    fields_.erase(oldest);
  }
  std::vector<int> d(static_cast<std::size_t>(spec.cellCount()), kUnreachable);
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
      if (!setup_.world->enterable(nb)) {
        continue;
      }
      const int j = nb.row * spec.cols + nb.col;
      if (d[static_cast<std::size_t>(j)] == kUnreachable) {
        d[static_cast<std::size_t>(j)] = d[static_cast<std::size_t>(i)] + 1;
        queue.push_back(j);
      }
    }
  }
  DistanceField& field = fields_[key];
  field.distance = std::move(d);
  field.last_use = field_uses_;
  return field.distance;
}

SweepSegment LawnmowerPlanner::segmentOf(const UavState& u, const Guide& g) {
  const int n = static_cast<int>(u.segments.size());
  if (g.pass % 2 == 0) {
    return u.segments[static_cast<std::size_t>(g.segment)];
  }
  SweepSegment s = u.segments[static_cast<std::size_t>(n - 1 - g.segment)];
  std::swap(s.from, s.to);
  return s;
}

void LawnmowerPlanner::startPhase(UavState& u, Guide& g, const Pose& pose) {
  g.phase_start_s = pose.time_s;
  if (u.segments.empty()) {
    g.budget_s = std::numeric_limits<double>::infinity();
    return;
  }
  const SweepSegment s = segmentOf(u, g);
  const geometry::Cell entry{s.from, s.col};
  const geometry::Cell exit{s.to, s.col};
  const int d = chebyshev(pose.cell, g.sweeping ? exit : entry);
  // Generous: a U-turn plus detours around obstacles, in diagonal-step times.
  const double step_s =
      std::sqrt(2.0) * setup_.map->prior.spec().cell_size / setup_.config->speed_mps;
  g.budget_s = (3.0 * d + 24.0) * step_s;
}

void LawnmowerPlanner::advance(UavState& u, Guide& g, const Pose& pose) {
  if (u.segments.empty()) {
    return;
  }
  for (int guard = 0; guard < 4 * static_cast<int>(u.segments.size()) + 4; ++guard) {
    const SweepSegment s = segmentOf(u, g);
    const int dir = s.to >= s.from ? 1 : -1;
    const bool over_budget = pose.time_s - g.phase_start_s > g.budget_s;
    bool done = false;
    if (!g.sweeping) {
      // Entry reached: within a cell of it, or already on the column past it.
      const bool near = chebyshev(pose.cell, {s.from, s.col}) <= 1;
      const bool past = std::abs(pose.cell.col - s.col) <= 1 &&
                        dir * (pose.cell.row - s.from) >= 0 && dir * (s.to - pose.cell.row) >= 0;
      if (near || past) {
        g.sweeping = true;
        startPhase(u, g, pose);
        continue;
      }
      done = over_budget;  // unreachable in time: skip the segment
    } else {
      done = dir * (pose.cell.row - s.to) >= 0 || over_budget;
    }
    if (!done) {
      return;
    }
    g.sweeping = false;
    ++g.segment;
    if (g.segment >= static_cast<int>(u.segments.size())) {
      // Pattern complete: fly it again in reverse order and direction.
      ++g.pass;
      g.segment = 0;
    }
    startPhase(u, g, pose);
  }
}

geometry::Cell LawnmowerPlanner::target(const UavState& u, const Guide& g, const Pose& pose) const {
  const SweepSegment s = segmentOf(u, g);
  if (!g.sweeping) {
    return {s.from, s.col};
  }
  const int dir = s.to >= s.from ? 1 : -1;
  int row = pose.cell.row + dir * lookahead_;
  row = dir > 0 ? std::clamp(row, s.from, s.to) : std::clamp(row, s.to, s.from);
  return {row, s.col};
}

PlanChoice LawnmowerPlanner::plan(const PlanRequest& request, Rng& /*rng*/) {
  UavState& u = uavs_[static_cast<std::size_t>(request.uav_index)];
  if (!u.started) {
    u.started = true;
    startPhase(u, u.guide, request.pose);
  }
  advance(u, u.guide, request.pose);
  PlanChoice out;
  out.turns.assign(static_cast<std::size_t>(horizon_), 0);
  if (u.segments.empty()) {
    return out;
  }
  RewardEvaluator& ev = request.reward->evaluator();
  const geometry::GridSpec& spec = setup_.map->prior.spec();
  const StepTiming timing = stepTiming(*setup_.config, spec);
  Guide g = u.guide;  // look-ahead copy: only executed steps advance the real guide
  Pose pose = request.pose;
  for (int k = 0; k < horizon_; ++k) {
    const geometry::Cell goal = target(u, g, pose);
    const std::vector<int>* field = g.sweeping ? nullptr : &distanceTo(goal);
    Turn best = 0;
    long long best_score = std::numeric_limits<long long>::max();
    for (const Turn t : {0, -1, 1}) {
      if (!ev.stepFeasible(pose, t)) {
        continue;
      }
      const Pose next = stepPose(pose, t, timing);
      const long long dr = next.cell.row - goal.row;
      const long long dc = next.cell.col - goal.col;
      long long score = dr * dr + dc * dc;  // squared distance [cells²]
      if (field != nullptr) {
        const int d = (*field)[static_cast<std::size_t>(next.cell.row * spec.cols + next.cell.col)];
        score += static_cast<long long>(d == kUnreachable ? 1 << 20 : d) * 1000000LL;
      }
      // A step after which no step is feasible boxes the UAV in: taken only when nothing else
      // is feasible. (A UAV entering its sweep facing the wrong way keeps flying away from the
      // goal, which moves with it; without this it flew straight into the map edge, where all
      // three moves leave the map, and stopped there. Now it turns along the edge and back.)
      bool dead_end = true;
      for (const Turn t2 : {0, -1, 1}) {
        if (ev.stepFeasible(next, t2)) {
          dead_end = false;
          break;
        }
      }
      if (dead_end) {
        score += kDeadEnd;
      }
      if (score < best_score) {
        best_score = score;
        best = t;
      }
    }
    out.turns[static_cast<std::size_t>(k)] = best;
    pose = stepPose(pose, best, timing);
    advance(u, g, pose);
  }
  return out;
}

}  // namespace deroa::planner
