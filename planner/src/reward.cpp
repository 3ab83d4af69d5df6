// SPDX-License-Identifier: MIT
#include "deroa/planner/reward.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>

#include "deroa/geometry/grid_spec.hpp"

namespace deroa::planner {

RewardParams rewardParams(const MissionConfig& config, double end_time_s,
                          const VisibilityCache* visibility) {
  RewardParams rp;
  rp.separation_m = config.separation_m;
  rp.comm_range_m = config.comm_range_m;
  rp.threshold = config.high_probability_threshold;
  rp.speed_mps = config.speed_mps;
  rp.step_time = config.step_time;
  rp.end_time_s = end_time_s;
  rp.horizon = config.planner.horizon;
  rp.inside = config.planner.weights_inside;
  rp.outside = config.planner.weights_outside;
  rp.visibility = visibility;
  return rp;
}

namespace {

TimedPoint pointOf(const geometry::GridSpec& spec, const Pose& pose) {
  const Eigen::Vector2d xy = geometry::cellCenter(spec, pose.cell);
  return {pose.time_s, xy.x(), xy.y()};
}

/// The prefix memo keeps at most this many prefixes of its deepest level: 3^7, i.e. prefixes
/// of up to 7 turns for ±45°, 4 for ±90°, 3 for ±135° and 180°.
constexpr int kMaxMemoLevel = 2187;
constexpr int kMaxMemoDepth = 7;  // of three turns, the fewest a TurnSet has

/// Distance checks skipped on a bound [m] keep this much room above d_1: far beyond the
/// rounding of coordinates in metres, so a skipped exact check could not have found d < d_1.
constexpr double kSeparationMargin = 1e-3;

int chebyshev(geometry::Cell a, geometry::Cell b) {
  return std::max(std::abs(a.row - b.row), std::abs(a.col - b.col));
}

/// Calls f(grid index) for each cell of the footprint at `pose` on the map and, with
/// `visibility`, in line of sight from the pose's cell.
template <typename F>
void forEachFootprintCell(const FootprintTables& tables, const geometry::GridSpec& spec,
                          const VisibilityCache* visibility, const Pose& pose, F&& f) {
  std::optional<VisibilityCache::From> sight;
  if (visibility != nullptr) {
    sight = visibility->from(pose.cell);
  }
  for (const Offset o : tables.footprint(pose.heading)) {
    const int r = pose.cell.row + o.drow;
    const int c = pose.cell.col + o.dcol;
    if (r >= 0 && r < spec.rows && c >= 0 && c < spec.cols && (!sight || sight->visible({r, c}))) {
      f(r * spec.cols + c);
    }
  }
}

/// Fastest motion along `path` [m/s] (+inf for a jump at one instant; 0 for a path that holds).
double maxSpeed(const TimedPath& path) {
  double v = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double d = std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y);
    const double dt = path[k].t - path[k - 1].t;
    if (d > 0.0) {
      v = std::max(v, dt > 0.0 ? d / dt : std::numeric_limits<double>::infinity());
    }
  }
  return v;
}

}  // namespace

PlannedFootprints plannedFootprints(const std::vector<Pose>& poses, const FootprintTables& tables,
                                    const geometry::GridSpec& spec,
                                    const VisibilityCache* visibility) {
  PlannedFootprints out;
  for (const Pose& p : poses) {
    out.poses.push_back(p.cell);
    out.times.push_back(p.time_s);
    forEachFootprintCell(tables, spec, visibility, p, [&](int i) { out.cells.push_back(i); });
    out.ends.push_back(static_cast<int>(out.cells.size()));
  }
  return out;
}

RewardEvaluator::RewardEvaluator(const WorldModel& world, const FootprintTables& tables,
                                 RewardParams params)
    : world_(world),
      tables_(tables),
      params_(params),
      timing_{world.spec().cell_size, params.speed_mps, params.step_time} {
  seen_.assign(static_cast<std::size_t>(world_.spec().cellCount()), 0U);
  s4_norm_ = 2.0 * params_.horizon * std::max(1, tables_.maxLeadingEdge());
  const double comm_sq = params_.comm_range_m * params_.comm_range_m;
  comm_sq_below_ = comm_sq * (1.0 - 1e-9);
  comm_sq_above_ = comm_sq * (1.0 + 1e-9);
  int footprint_reach = 0;
  for (int h = 0; h < kHeadingCount; ++h) {
    for (const Offset o : tables_.footprint(h)) {
      footprint_reach = std::max({footprint_reach, std::abs(o.drow), std::abs(o.dcol)});
    }
  }
  stamp_reach_ = params_.horizon + 2 * footprint_reach;
  for (int h = 0; h < kHeadingCount; ++h) {
    for (const Turn turn : tables_.turns()) {
      Edge& e = edges_[static_cast<std::size_t>(h * kHeadingCount + turnedHeading(h, turn))];
      for (const Offset o : tables_.leadingEdge(h, turn)) {
        const int memo =
            params_.visibility != nullptr ? params_.visibility->memoIndex(o.drow, o.dcol) : -1;
        e.cells.push_back({o, o.drow * world_.cols() + o.dcol, memo});
        e.reach = std::max({e.reach, std::abs(o.drow), std::abs(o.dcol)});
      }
    }
  }
  // Prefixes of up to L − 1 turns (the full plan is the optimizers' own cache), at most
  // kMaxMemoLevel nodes on the deepest level.
  const int base = tables_.turns().size();
  memo_depth_ = 0;
  for (int level = base;
       params_.memoize_prefixes && memo_depth_ < params_.horizon - 1 && level <= kMaxMemoLevel;
       level *= base) {
    ++memo_depth_;
  }
  memo_offset_.assign(static_cast<std::size_t>(memo_depth_) + 1, 0);
  int nodes = 0;
  int level = 1;
  for (int k = 1; k <= memo_depth_; ++k) {
    level *= base;
    memo_offset_[static_cast<std::size_t>(k)] = nodes;
    nodes += level;
  }
  memo_.assign(static_cast<std::size_t>(nodes), PrefixState{});
}

void RewardEvaluator::begin(const Pose& start, const std::vector<const NeighbourPlan*>& neighbours,
                            bool others_working, AllocationView share) {
  start_ = start;
  neighbours_ = neighbours;
  others_working_ = others_working;
  share_ = share;
  phi_scale_ = 0.0;
  if (share_.allocation != nullptr && params_.attraction_weight > 0.0) {
    const double phi = share_.allocation->attraction(share_.uav_index, start.cell);
    if (phi > 0.0) {
      phi_start_ = std::log(phi);
      phi_scale_ =
          params_.horizon * world_.spec().cell_size / share_.allocation->attractionLength();
    }
  }
  if (eval_epoch_ >= std::numeric_limits<std::uint32_t>::max() - 1000000U) {
    std::fill(seen_.begin(), seen_.end(), 0U);
    for (PrefixState& m : memo_) {
      m.stamp = 0U;
    }
    eval_epoch_ = 0;
  }
  call_epoch_ = ++eval_epoch_;
  memo_cells_.clear();
  if (params_.detection_objective) {
    const double peak = params_.forecast != nullptr ? params_.forecast->peak() : 1.0;
    detection_scale_ = params_.horizon * std::max(1, tables_.maxLeadingEdge()) * peak;
  }
  stampFootprints();
  base_cursor_.assign(neighbours_.size(), 0);
  for (std::size_t n = 0; n < neighbours_.size(); ++n) {
    const TimedPath& path = neighbours_[n]->path;
    int k = 0;
    while (k + 1 < static_cast<int>(path.size()) && path[k + 1].t <= start.time_s) {
      ++k;
    }
    base_cursor_[n] = k;
  }
  cursor_ = base_cursor_;
  classifyNeighbours();
}

/// Marks the cells seen already for this call: the footprint at the start and the cells the
/// neighbours' plans will observe. Planned poses too far from the start for any plan of this
/// call to reach their cells are left out (evaluate never reads those cells).
void RewardEvaluator::stampFootprints() {
  const CellShift at_start = beliefAt(start_.time_s).shift;
  forEachFootprintCell(tables_, world_.spec(), params_.visibility, start_, [&](int i) {
    const int s = stampIndex(i, at_start);
    if (s >= 0) seen_[static_cast<std::size_t>(s)] = call_epoch_;
  });
  for (const NeighbourPlan* nb : neighbours_) {
    if (!nb->planned) {
      continue;
    }
    const PlannedFootprints& f = *nb->planned;
    int first = 0;
    for (std::size_t k = 0; k < f.poses.size(); ++k) {
      const int last = f.ends[k];
      if (chebyshev(f.poses[k], start_.cell) <= stamp_reach_) {
        const CellShift shift = beliefAt(f.times[k]).shift;
        for (int c = first; c < last; ++c) {
          const int cell = stampIndex(f.cells[static_cast<std::size_t>(c)], shift);
          if (cell >= 0) seen_[static_cast<std::size_t>(cell)] = call_epoch_;
        }
      }
      first = last;
    }
  }
}

RewardEvaluator::StepBelief RewardEvaluator::beliefAt(double t_s) const {
  if (params_.forecast == nullptr) return {world_.probabilityData(), {}};
  const int j = params_.forecast->frameAt(t_s);
  return {params_.forecast->frame(j), params_.forecast->shift(j)};
}

int RewardEvaluator::stampIndex(int i, CellShift s) const {
  if (s.drow == 0 && s.dcol == 0) return i;
  const int cols = world_.cols();
  const int r = i / cols - s.drow;
  const int c = i % cols - s.dcol;
  return r >= 0 && r < world_.rows() && c >= 0 && c < cols ? r * cols + c : -1;
}

/// Decides per neighbour, from the distance of its path to the start, which per-step checks
/// evaluate() needs. During step k of a plan the UAV is within k·√2·cell of the start (reach =
/// L·√2·cell for the whole plan). Neighbours whose whole path is farther than d_1 + reach cannot
/// violate S1, and those whose whole path lies within d_2 − reach keep S2 connected: no per-step
/// checks for them. A neighbour's S1 check starts at the first step that could bring the UAV
/// within d_1 of its path (1 mm of room, see kSeparationMargin).
void RewardEvaluator::classifyNeighbours() {
  const double step_reach = std::sqrt(2.0) * world_.spec().cell_size;
  const double reach = params_.horizon * step_reach;
  const Eigen::Vector2d s0 = geometry::cellCenter(world_.spec(), start_.cell);
  const std::size_t count = neighbours_.size();
  sep_needed_.assign(count, 1);
  max_speed_.assign(count, 0.0);
  separation_watch_.clear();
  connection_watch_.clear();
  gaps_.assign(count, Gap{});
  start_gap_.assign(count, 0.0);
  std::vector<double> dmin(count, std::numeric_limits<double>::infinity());
  always_connected_ = false;
  for (std::size_t n = 0; n < count; ++n) {
    const TimedPath& path = neighbours_[n]->path;
    double dmax = 0.0;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const Eigen::Vector2d p(path[k].x, path[k].y);
      dmax = std::max(dmax, (p - s0).norm());
      if (k + 1 < path.size()) {
        const Eigen::Vector2d q(path[k + 1].x, path[k + 1].y);
        const Eigen::Vector2d d = q - p;
        const double dd = d.squaredNorm();
        const double tau = dd > 0.0 ? std::clamp((s0 - p).dot(d) / dd, 0.0, 1.0) : 0.0;
        dmin[n] = std::min(dmin[n], (p + tau * d - s0).norm());
      } else {
        dmin[n] = std::min(dmin[n], (p - s0).norm());
      }
    }
    max_speed_[n] = maxSpeed(path);
    if (!path.empty()) {
      start_gap_[n] = (positionAt(path, start_.time_s) - s0).norm();
    }
    // d_1 = 0 constrains nothing (a distance is never below 0).
    sep_needed_[n] =
        path.empty() || params_.separation_m <= 0.0 || dmin[n] > params_.separation_m + reach ? 0
                                                                                              : 1;
    always_connected_ =
        always_connected_ || (!path.empty() && dmax + reach <= params_.comm_range_m);
  }
  for (std::size_t n = 0; n < count; ++n) {
    if (neighbours_[n]->path.empty()) {
      continue;
    }
    const bool never_connected = dmin[n] > params_.comm_range_m + reach;
    const bool s2_needed = !always_connected_ && !never_connected;
    if (sep_needed_[n] == 0 && !s2_needed) {
      continue;
    }
    const double room = dmin[n] - params_.separation_m - kSeparationMargin;
    if (room < reach && params_.separation_m > 0.0) {
      const int first_step = std::max(1, static_cast<int>(std::floor(room / step_reach)) + 1);
      separation_watch_.push_back({n, first_step});
    } else {
      connection_watch_.push_back({n, params_.horizon + 1});
    }
  }
  std::stable_sort(separation_watch_.begin(), separation_watch_.end(),
                   [](const Watch& a, const Watch& b) { return a.first_step < b.first_step; });
}

/// Whether neighbour n comes closer than d_1 to the motion a0 → a1 during the step, given
/// `end_sq`, their squared distance at a1's time, `gap`, a lower bound of their distance at
/// a0's time (−inf if unknown), and `closing`, the most the step can change their distance
/// (the step's length plus the neighbour's fastest speed × the step's time). Along the step the
/// distance stays ≥ end − closing, and ≥ (gap + end − closing) / 2 (a point closer than that
/// could not be reached from both ends), so the exact minimum is only computed when neither
/// bound keeps them d_1 + 1 mm apart.
bool RewardEvaluator::tooClose(std::size_t n, const TimedPoint& a0, const TimedPoint& a1,
                               double closing, double gap, double end_sq, int& cursor) const {
  const double apart = params_.separation_m + kSeparationMargin;
  if (end_sq >= (apart + closing) * (apart + closing)) {
    return false;
  }
  if (gap + std::sqrt(end_sq) - closing >= 2.0 * apart) {
    return false;
  }
  return segmentMinDistance(a0, a1, neighbours_[n]->path, cursor) < params_.separation_m;
}

/// S2 at a step's end from the squared distance `end_sq`: the same answer as comparing its
/// square root with d_2, which is only taken near the threshold.
bool RewardEvaluator::withinCommRange(double end_sq) const {
  if (end_sq < comm_sq_below_) {
    return true;
  }
  if (end_sq > comm_sq_above_) {
    return false;
  }
  return std::sqrt(end_sq) <= params_.comm_range_m;
}

/// S1 and S2 of step `step` (1-based) a0 → a1, `step_m` long, after `travelled` metres of the
/// plan: false when a neighbour comes closer than d_1; `connected` when one is within d_2 at
/// a1's time (or always_connected_). Only the neighbours that can reach d_1 by this step get
/// the S1 check, and of those only the ones a lower bound of their distance at a0 does not keep
/// apart for the whole step: the distance at the call's start less what both flew since, or
/// their distance at the end of the previous step when this evaluation computed it. The others
/// are asked for S2 only, and only until one of them connects. (The order does not matter: S1
/// fails if any neighbour fails it, S2 holds if any connects, each neighbour has its cursor.)
bool RewardEvaluator::stepClear(int step, const TimedPoint& a0, const TimedPoint& a1, double step_m,
                                double travelled, bool& connected) {
  connected = always_connected_;
  const std::uint64_t serial = ++step_serial_;
  const double apart = params_.separation_m + kSeparationMargin;
  const double elapsed = a0.t - start_.time_s;
  auto endSq = [&](std::size_t n) {
    Gap& g = gaps_[n];
    g.end_sq = segmentEndDistanceSquared(a0, a1, neighbours_[n]->path, cursor_[n]);
    g.serial = serial;
    return g.end_sq;
  };
  std::size_t i = 0;
  for (; i < separation_watch_.size() && separation_watch_[i].first_step <= step; ++i) {
    const std::size_t n = separation_watch_[i].neighbour;
    const double closing = step_m + max_speed_[n] * (a1.t - a0.t);
    const double need = apart + closing;  // a distance at a0 this large keeps them apart
    double gap = start_gap_[n] - travelled - max_speed_[n] * elapsed;
    const Gap& before = gaps_[n];
    const bool known = before.serial == serial - 1;  // the distance at a0 itself, squared
    if (gap >= need || (known && before.end_sq >= need * need)) {
      continue;  // cannot come within d_1 during this step; S2 below if needed
    }
    if (known) {
      gap = std::max(gap, std::sqrt(before.end_sq));
    }
    const double end_sq = endSq(n);
    if (tooClose(n, a0, a1, closing, gap, end_sq, cursor_[n])) {
      return false;
    }
    connected = connected || withinCommRange(end_sq);
  }
  for (std::size_t j = 0; j < i && !connected; ++j) {
    const std::size_t n = separation_watch_[j].neighbour;
    if (gaps_[n].serial != serial) {
      connected = withinCommRange(endSq(n));
    }
  }
  for (; i < separation_watch_.size() && !connected; ++i) {
    connected = withinCommRange(endSq(separation_watch_[i].neighbour));
  }
  for (std::size_t j = 0; j < connection_watch_.size() && !connected; ++j) {
    connected = withinCommRange(endSq(connection_watch_[j].neighbour));
  }
  return true;
}

bool RewardEvaluator::stepFeasible(const Pose& pose, Turn turn) {
  const geometry::GridSpec& spec = world_.spec();
  const Pose next = stepPose(pose, turn, timing_);
  if (!world_.enterable(next.cell)) {
    return false;
  }
  const TimedPoint a0 = pointOf(spec, pose);
  const TimedPoint a1 = pointOf(spec, next);
  const double step_m = stepLength(next.heading, spec.cell_size);
  for (std::size_t n = 0; n < neighbours_.size(); ++n) {
    if (sep_needed_[n] == 0) {
      continue;  // provably farther than d_1 + reach
    }
    int cursor = 0;
    const double end_sq = segmentEndDistanceSquared(a0, a1, neighbours_[n]->path, cursor);
    const double closing = step_m + max_speed_[n] * (a1.t - a0.t);
    if (tooClose(n, a0, a1, closing, -std::numeric_limits<double>::infinity(), end_sq, cursor)) {
      return false;
    }
  }
  return true;
}

/// HC and ΔC of one step (Eq. 5): the cells of `edge` (the step's leading edge) around `cell`
/// that are on the map, enterable, not seen before this evaluation (start footprint, the
/// neighbours' plans; stamp call_epoch_), not counted by it yet (stamp `epoch`) and in line of
/// sight, in the edge's order. They are stamped `epoch`, and recorded for the prefix memo when
/// `record`. The hot loop of the reward: offsets come as grid-index differences, and only an
/// edge that may leave the map is checked cell by cell.
void RewardEvaluator::countLeadingEdge(const Edge& edge, geometry::Cell cell,
                                       const StepBelief& belief, std::uint32_t epoch, bool record,
                                       double& hc, double& dc) {
  const int rows = world_.rows();
  const int cols = world_.cols();
  const std::uint32_t pre = call_epoch_;
  const double inv_tau = params_.threshold > 0.0 ? 1.0 / params_.threshold : 0.0;
  const bool raw = params_.detection_objective;
  const bool shifted = belief.shift.drow != 0 || belief.shift.dcol != 0;
  // Raw arrays: the stores to seen_ would otherwise make the compiler reload every vector.
  std::uint32_t* seen = seen_.data();
  const std::uint8_t* blocked = world_.blockedData();
  const float* probability = belief.probability;
  const std::uint8_t* seen_before = world_.seenData();
  std::optional<VisibilityCache::From> sight;
  if (params_.visibility != nullptr) {
    sight = params_.visibility->from(cell);
  }
  const bool on_map = cell.row >= edge.reach && cell.row + edge.reach < rows &&
                      cell.col >= edge.reach && cell.col + edge.reach < cols;
  const int base = cell.row * cols + cell.col;
  double high = hc;  // the same sums, in the same order, kept in registers
  double unseen = dc;
  for (const EdgeCell& e : edge.cells) {
    const int r = cell.row + e.offset.drow;
    const int c = cell.col + e.offset.dcol;
    if (!on_map && (r < 0 || r >= rows || c < 0 || c >= cols)) {
      continue;
    }
    const int i = base + e.linear;
    // The stamp of the cell the mass came from (itself without drift); none off the map.
    const int s = shifted ? stampIndex(i, belief.shift) : i;
    if ((s >= 0 && (seen[s] == epoch || seen[s] == pre)) || blocked[i] != 0) {
      continue;
    }
    if (sight && !sight->visible({r, c}, e.memo)) {
      continue;  // hidden by terrain from this pose
    }
    if (s >= 0) {
      seen[s] = epoch;
      if (record) {
        memo_cells_.push_back(s);
      }
    }
    const double p = probability[i];
    if (raw) {
      high += p;
    } else {
      high += inv_tau > 0.0 ? std::min(1.0, p * inv_tau) : (p > 0.0 ? 1.0 : 0.0);
    }
    if (seen_before[i] == 0) {
      unseen += 1.0;
    }
  }
  hc = high;
  dc = unseen;
}

RewardBreakdown RewardEvaluator::evaluate(const Turn* plan) {
  RewardBreakdown out;
  const geometry::GridSpec& spec = world_.spec();
  const int horizon = params_.horizon;
  const std::uint32_t epoch = ++eval_epoch_;
  const std::uint32_t pre = call_epoch_;
  std::copy(base_cursor_.begin(), base_cursor_.end(), cursor_.begin());
  ++step_serial_;  // no step of an earlier evaluation is this one's previous step

  out.inside = world_.prior(start_.cell) > params_.threshold;
  const RewardWeights& w = out.inside ? params_.inside : params_.outside;
  const std::size_t n_neighbours = neighbours_.size();

  Pose pose = start_;
  int connected_steps = 0;
  bool feasible = true;
  double hc = 0.0;
  double dc = 0.0;
  double travelled = 0.0;  // length of the steps flown so far [m]
  // Resume after the longest prefix of `plan` memoized in this call (see PrefixState): its
  // state, and its counted cells stamped again for this evaluation.
  std::array<std::size_t, kMaxMemoDepth + 1> node{};
  int k0 = 0;
  {
    const TurnSet& turns = tables_.turns();
    const auto base = static_cast<std::size_t>(turns.size());
    std::size_t code = 0;
    bool chain = true;
    for (int k = 1; k <= memo_depth_; ++k) {
      code = code * base + turns.digit(plan[k - 1]);
      node[static_cast<std::size_t>(k)] =
          static_cast<std::size_t>(memo_offset_[static_cast<std::size_t>(k)]) + code;
      chain = chain && memo_[node[static_cast<std::size_t>(k)]].stamp == pre;
      if (chain) {
        k0 = k;
      }
    }
  }
  if (k0 > 0) {
    std::uint32_t* seen = seen_.data();
    const int* cells = memo_cells_.data();
    for (int k = 1; k <= k0; ++k) {
      const PrefixState& m = memo_[node[static_cast<std::size_t>(k)]];
      const int end = m.cells_end;
      for (int c = m.cells_begin; c < end; ++c) {
        seen[cells[c]] = epoch;
      }
    }
    const PrefixState& m = memo_[node[static_cast<std::size_t>(k0)]];
    pose = m.pose;
    hc = m.hc;
    dc = m.dc;
    connected_steps = m.connected_steps;
    travelled = m.travelled;
    out.turns = m.turns;
    out.steps = k0;
  }
  TimedPoint prev = pointOf(spec, pose);
  for (int k = k0; k < horizon; ++k) {
    const Turn turn = plan[k];
    const int cells_begin = static_cast<int>(memo_cells_.size());
    const Pose next = stepPose(pose, turn, timing_);
    if (next.time_s > params_.end_time_s) {
      break;  // the mission ends before this step: the rest of the plan is never flown
    }
    if (!world_.enterable(next.cell)) {
      feasible = false;
      break;
    }
    const TimedPoint cur = pointOf(spec, next);
    const double step_m = stepLength(next.heading, spec.cell_size);
    bool connected = false;
    if (!stepClear(k + 1, prev, cur, step_m, travelled, connected)) {
      feasible = false;
      break;
    }
    travelled += step_m;
    if (connected) {
      ++connected_steps;
    }
    out.turns += std::abs(turn);
    countLeadingEdge(edge(pose.heading, next.heading), next.cell, beliefAt(next.time_s), epoch,
                     k < memo_depth_, hc, dc);
    ++out.steps;
    pose = next;
    prev = cur;
    if (k < memo_depth_) {
      PrefixState& m = memo_[node[static_cast<std::size_t>(k) + 1]];
      m.stamp = pre;
      m.pose = pose;
      m.hc = hc;
      m.dc = dc;
      m.connected_steps = connected_steps;
      m.travelled = travelled;
      m.turns = out.turns;
      m.cells_begin = cells_begin;
      m.cells_end = static_cast<int>(memo_cells_.size());
    }
  }
  out.feasible = feasible;
  out.feasible_steps = out.steps;
  out.hc = hc;
  out.dc = dc;
  out.s3 = 1.0 - static_cast<double>(out.turns) / (tables_.turns().maxTurn() * horizon);
  out.s4 = std::min(1.0, (hc + dc) / s4_norm_);
  if (n_neighbours == 0) {
    out.s2 = others_working_ ? 0.0 : 1.0;
  } else {
    out.s2 = out.steps > 0 ? static_cast<double>(connected_steps) / out.steps : 1.0;
  }
  if (!feasible) {
    out.value = -2.0 + static_cast<double>(out.feasible_steps) / horizon;
    return out;
  }
  if (params_.detection_objective) {
    out.value = detection_scale_ > 0.0 ? std::min(1.0, hc / detection_scale_) : 0.0;
  } else {
    out.value = w.beta2 * out.s2 + w.beta3 * out.s3 + w.beta4 * out.s4;
  }
  if (phi_scale_ > 0.0) {
    const double phi = share_.allocation->attraction(share_.uav_index, pose.cell);
    const double climb = phi > 0.0 ? std::log(phi) - phi_start_ : -phi_scale_;
    out.s5 = 0.5 + 0.5 * std::clamp(climb / phi_scale_, -1.0, 1.0);
    out.value += params_.attraction_weight * out.s5;
  }
  return out;
}

}  // namespace deroa::planner
