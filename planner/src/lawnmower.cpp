// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>

#include "deroa/planner/lawnmower_planner.hpp"

namespace deroa::planner {

nlohmann::json LawnmowerPlanner::budget(const MissionConfig& /*config*/) {
  return {{"fitness_calls_per_cycle", 0}, {"note", "boustrophedon strips; no reward evaluations"}};
}

LawnmowerPlanner::LawnmowerPlanner(const PlannerSetup& setup)
    : setup_(setup),
      horizon_(setup.config->planner.horizon),
      fields_(*setup.world,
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
  const int d = chebyshevCells(pose.cell, g.sweeping ? exit : entry);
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
      const bool near = chebyshevCells(pose.cell, {s.from, s.col}) <= 1;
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
  const geometry::GridSpec& spec = setup_.map->prior.spec();
  // The look-ahead copy of the guide: only executed steps advance the real one.
  out.turns = guidedTurns(
      horizon_, request.pose, u.guide, request.reward->evaluator(), TurnSet(),
      stepTiming(*setup_.config, spec), spec.cols, 1,
      [&](const Pose& pose, const Guide& g) {
        const geometry::Cell goal = target(u, g, pose);
        return GuidedGoal{goal, g.sweeping ? nullptr : &fields_.to(goal)};
      },
      [&](Guide& g, const Pose& pose) { advance(u, g, pose); });
  return out;
}

}  // namespace deroa::planner
