// SPDX-License-Identifier: MIT
#include "deroa/planner/pattern_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace deroa::planner {

namespace {

/// Appends `more` to `path`, without repeating a shared joint (a triangle's datum).
void append(PatternPath& path, const PatternPath& more) {
  for (const GridPoint& p : more) {
    if (!path.empty() && std::abs(path.back().row - p.row) < 1e-9 &&
        std::abs(path.back().col - p.col) < 1e-9) {
      continue;
    }
    path.push_back(p);
  }
}

double squaredDistance(GridPoint p, geometry::Cell c) {
  return (p.row - c.row) * (p.row - c.row) + (p.col - c.col) * (p.col - c.col);
}

/// `members` ordered by key(start) (stable): who takes which contiguous part.
std::vector<int> rankedBy(const std::vector<int>& members, const std::vector<double>& key) {
  std::vector<int> order(members.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)];
  });
  std::vector<int> ranked;
  for (const int i : order) ranked.push_back(members[static_cast<std::size_t>(i)]);
  return ranked;
}

}  // namespace

nlohmann::json PatternPlanner::budget(const MissionConfig& /*config*/) {
  return {{"fitness_calls_per_cycle", 0},
          {"note", "IAMSAR search pattern followed cell by cell; no reward evaluations"}};
}

nlohmann::json PatternPlanner::settings(const MissionConfig& config) {
  const PatternSettings& p = config.planner.pattern;
  nlohmann::json s = nlohmann::json::object();
  if (p.datum_xy) s["pattern_datum_xy"] = {p.datum_xy->x(), p.datum_xy->y()};
  if (p.datum_lat_lon) s["pattern_datum_lat_lon"] = {p.datum_lat_lon->x(), p.datum_lat_lon->y()};
  if (p.spacing_m) s["pattern_spacing_m"] = *p.spacing_m;
  if (p.coverage_factor != 1.0) s["pattern_coverage_factor"] = p.coverage_factor;
  if (p.orientation_deg) s["pattern_orientation_deg"] = *p.orientation_deg;
  if (p.radius_m) s["pattern_radius_m"] = *p.radius_m;
  return s;
}

PatternPlanner::PatternPlanner(const PlannerSetup& setup, SearchPattern pattern)
    : setup_(setup),
      horizon_(setup.config->planner.horizon),
      turns_(setup.config->turns),
      // Deep enough to see round a U-turn: four steps of 45°, two of 90° or 135°, one of 180°.
      lookahead_((4 + turns_.maxTurn() - 1) / turns_.maxTurn()),
      timing_(stepTiming(*setup.config, setup.world->spec())),
      fields_(*setup.world,
              std::max<std::size_t>(65, 2 * static_cast<std::size_t>(setup.config->uav_count))) {
  const geometry::GridSpec& spec = setup.world->spec();
  const PatternSettings& settings = setup.config->planner.pattern;
  const geometry::Cell datum = patternDatumCell(settings, setup.map->prior, *setup.world);
  frame_.datum = {static_cast<double>(datum.row), static_cast<double>(datum.col)};
  const double w_m = sweepWidthM(setup.tables->shape().semi_minor_m, spec.cell_size);
  frame_.spacing = std::max(1.0, trackSpacingM(settings, w_m) / spec.cell_size);
  frame_.radius =
      settings.radius_m ? std::max(1.0, *settings.radius_m / spec.cell_size) : 5.0 * frame_.spacing;
  frame_.row_min = spec.rows;
  frame_.col_min = spec.cols;
  frame_.row_max = -1;
  frame_.col_max = -1;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      if (!setup.world->enterable({r, c})) continue;
      frame_.row_min = std::min(frame_.row_min, r);
      frame_.row_max = std::max(frame_.row_max, r);
      frame_.col_min = std::min(frame_.col_min, c);
      frame_.col_max = std::max(frame_.col_max, c);
    }
  }
  const bool tall = frame_.row_max - frame_.row_min >= frame_.col_max - frame_.col_min;
  const double default_orientation =
      pattern == SearchPattern::CreepingLine ? (tall ? 0.0 : 90.0) : 0.0;
  frame_.orientation_deg = settings.orientation_deg.value_or(default_orientation);

  std::vector<int> members = setup.uavs;
  if (members.empty()) {
    members.resize(static_cast<std::size_t>(setup.config->uav_count));
    std::iota(members.begin(), members.end(), 0);
  }
  uavs_.resize(static_cast<std::size_t>(setup.config->uav_count));
  // Reachable from a start: the cells its distance field reaches (one field per component).
  for (const int m : members) {
    UavState& u = uavs_[static_cast<std::size_t>(m)];
    const geometry::Cell start = setup.starts[static_cast<std::size_t>(m)];
    for (const int other : members) {
      const UavState& o = uavs_[static_cast<std::size_t>(other)];
      if (other == m || !o.reach) continue;
      if ((*o.reach)[static_cast<std::size_t>(start.row * spec.cols + start.col)] !=
          kUnreachableCell) {
        u.reach = o.reach;
        break;
      }
    }
    if (!u.reach) u.reach = std::make_shared<const std::vector<int>>(fields_.to(start));
  }
  layOut(pattern, members);
  for (UavState& u : uavs_) u.reach.reset();
}

std::vector<geometry::Cell> PatternPlanner::trackCells(const PatternPath& path,
                                                       const UavState& u) const {
  const geometry::GridSpec& spec = setup_.world->spec();
  std::vector<geometry::Cell> cells;
  for (const geometry::Cell c : rasterizePath(path)) {
    if (!setup_.world->enterable(c)) continue;
    if (u.reach &&
        (*u.reach)[static_cast<std::size_t>(c.row * spec.cols + c.col)] == kUnreachableCell) {
      continue;
    }
    if (cells.empty() || !(cells.back() == c)) cells.push_back(c);
  }
  return cells;
}

void PatternPlanner::setPaths(int uav, const PatternPath& pass0, const PatternPath& pass1) {
  UavState& u = uavs_[static_cast<std::size_t>(uav)];
  u.paths = {pass0, pass1};
  u.tracks = {trackCells(pass0, u), trackCells(pass1, u)};
}

void PatternPlanner::layOut(SearchPattern pattern, const std::vector<int>& members) {
  const int n = static_cast<int>(members.size());
  const auto start = [&](int m) { return setup_.starts[static_cast<std::size_t>(m)]; };
  switch (pattern) {
    case SearchPattern::ExpandingSquare: {
      for (int i = 0; i < n; ++i) {
        const PatternPath spiral = expandingSquare(frame_, i + 1, n);
        setPaths(members[static_cast<std::size_t>(i)], spiral, spiral);
      }
      return;
    }
    case SearchPattern::Sector: {
      const int sets = (n + 2) / 3;
      const std::vector<PatternPath> first = sectorTriangles(frame_, 3 * sets);
      const std::vector<PatternPath> second = sectorTriangles(frame_, 3 * sets, 30.0 / sets);
      for (int i = 0; i < n; ++i) {
        PatternPath a;
        PatternPath b;
        for (int t = i; t < 3 * sets; t += n) {
          append(a, first[static_cast<std::size_t>(t)]);
          append(b, second[static_cast<std::size_t>(t)]);
        }
        setPaths(members[static_cast<std::size_t>(i)], a, b);
      }
      return;
    }
    case SearchPattern::CreepingLine:
    case SearchPattern::Rings: {
      const bool rings = pattern == SearchPattern::Rings;
      const std::vector<PatternPath> pieces = rings ? ringLoops(frame_) : creepingLineLegs(frame_);
      const UavState everywhere;  // no reach filter: the enterable cells weigh a piece
      std::vector<double> weights;
      for (const PatternPath& p : pieces) {
        weights.push_back(static_cast<double>(trackCells(p, everywhere).size()));
      }
      const std::vector<int> part = splitContiguous(weights, n);
      // Creeping line: blocks of legs across the area, UAVs in the order of their starts
      // across it; rings: blocks from the datum out, the UAV starting nearest it innermost.
      const GridPoint across = bearingStep(frame_.orientation_deg + 90.0);
      std::vector<double> key;
      for (const int m : members) {
        const geometry::Cell s = start(m);
        key.push_back(rings ? squaredDistance(frame_.datum, s)
                            : s.row * across.row + s.col * across.col);
      }
      const std::vector<int> ranked = rankedBy(members, key);
      for (int k = 0; k < n; ++k) {
        const int m = ranked[static_cast<std::size_t>(k)];
        std::vector<PatternPath> block;
        for (std::size_t j = 0; j < pieces.size(); ++j) {
          if (part[j] == k) block.push_back(pieces[j]);
        }
        PatternPath path;
        if (rings) {
          for (const PatternPath& ring : block) append(path, ring);
        } else if (!block.empty()) {
          // Start at whichever end of the block is nearest the UAV's start: first or last leg,
          // either way along it (consecutive legs stay joined at the area's edge).
          PatternPath best;
          for (const bool reversed : {false, true}) {
            for (const bool flipped : {false, true}) {
              PatternPath option;
              for (std::size_t j = 0; j < block.size(); ++j) {
                PatternPath leg = block[reversed ? block.size() - 1 - j : j];
                if (flipped) std::reverse(leg.begin(), leg.end());
                append(option, leg);
              }
              if (best.empty() || squaredDistance(option.front(), start(m)) <
                                      squaredDistance(best.front(), start(m))) {
                best = option;
              }
            }
          }
          path = best;
        }
        setPaths(m, path, path);
      }
      return;
    }
  }
}

void PatternPlanner::startGoal(const UavState& u, Guide& g, const Pose& pose) {
  g.since_s = pose.time_s;
  const std::vector<geometry::Cell>& track = u.tracks[static_cast<std::size_t>(g.pass)];
  if (g.next >= track.size()) {
    g.budget_s = 0.0;
    return;
  }
  const geometry::Cell goal = track[g.next];
  int d = chebyshevCells(pose.cell, goal);
  if (d > 2) {
    const geometry::GridSpec& spec = setup_.world->spec();
    const int steps =
        fields_.to(goal)[static_cast<std::size_t>(pose.cell.row * spec.cols + pose.cell.col)];
    if (steps != kUnreachableCell) d = std::max(d, steps);
  }
  // Generous: turning round plus detours, in diagonal-step times.
  g.budget_s = (3.0 * d + 24.0) * timing_.seconds(1);
}

void PatternPlanner::advance(const UavState& u, Guide& g, const Pose& pose) {
  if (!g.started) {
    g.started = true;  // the first goal's time budget runs from the first planning call
    startGoal(u, g, pose);
  }
  const std::size_t longest = std::max(u.tracks[0].size(), u.tracks[1].size());
  for (std::size_t guard = 0; guard < 2 * longest + 4; ++guard) {
    const std::vector<geometry::Cell>& track = u.tracks[static_cast<std::size_t>(g.pass)];
    if (g.next >= track.size()) {
      // Done: fly the pattern again (the other pass when it has cells).
      g.next = 0;
      if (!u.tracks[static_cast<std::size_t>(1 - g.pass)].empty()) g.pass = 1 - g.pass;
      if (u.tracks[static_cast<std::size_t>(g.pass)].empty()) return;
      startGoal(u, g, pose);
      continue;
    }
    const bool reached = chebyshevCells(pose.cell, track[g.next]) <= 1;
    if (!reached && pose.time_s - g.since_s <= g.budget_s) return;
    ++g.next;  // reached, or not reachable in time: the next track cell
    startGoal(u, g, pose);
  }
}

PlanChoice PatternPlanner::plan(const PlanRequest& request, Rng& /*rng*/) {
  UavState& u = uavs_[static_cast<std::size_t>(request.uav_index)];
  advance(u, u.guide, request.pose);
  PlanChoice out;
  // The look-ahead copy of the guide: only executed steps advance the real one.
  out.turns = guidedTurns(
      horizon_, request.pose, u.guide, request.reward->evaluator(), turns_, timing_,
      setup_.world->spec().cols, lookahead_,
      [&](const Pose& pose, const Guide& g) {
        const std::vector<geometry::Cell>& track = u.tracks[static_cast<std::size_t>(g.pass)];
        if (g.next >= track.size()) {
          // Without a track (no part, or none of it reachable): straight on, turning at edges.
          return GuidedGoal{{pose.cell.row + 3 * kHeadingDRow[pose.heading],
                             pose.cell.col + 3 * kHeadingDCol[pose.heading]}};
        }
        const geometry::Cell goal = track[g.next];
        return GuidedGoal{goal, chebyshevCells(pose.cell, goal) > 2 ? &fields_.to(goal) : nullptr};
      },
      [&](Guide& g, const Pose& pose) { advance(u, g, pose); });
  return out;
}

}  // namespace deroa::planner
