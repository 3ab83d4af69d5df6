// SPDX-License-Identifier: MIT
#include "deroa/planner/dmpc.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "deroa/geometry/error.hpp"
#include "deroa/planner/faults.hpp"
#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/memory_budget.hpp"
#include "deroa/planner/metrics.hpp"
#include "deroa/planner/planner_registry.hpp"
#include "deroa/planner/reward.hpp"
#include "deroa/planner/rng.hpp"
#include "deroa/planner/simplify.hpp"
#include "deroa/planner/turn_planner.hpp"

namespace deroa::planner {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string cellText(geometry::Cell c) {
  return "[" + std::to_string(c.row) + ", " + std::to_string(c.col) + "]";
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Automatic start placement: a start cell needs this many free, on-map cells straight ahead
// along fleet.start_heading_deg. The whole fleet shares that heading and speed, so flying
// straight keeps the starting distances (all >= d_1): no UAV's start can block another's first
// steps, and a UAV cannot start facing the map edge, a wall or a one-cell dead end.
constexpr int kStartRunSteps = 3;

bool freeCell(const PlanningMap& map, geometry::Cell c) {
  return map.prior.spec().contains(c) && map.obstacle(c) == 0;
}

geometry::Cell stepCell(geometry::Cell c, int heading) {
  return {c.row + kHeadingDRow[heading], c.col + kHeadingDCol[heading]};
}

/// Free on-map cells straight ahead of `c` along `heading`, counted up to `max_steps`.
int clearRun(const PlanningMap& map, geometry::Cell c, int heading, int max_steps) {
  int n = 0;
  while (n < max_steps) {
    c = stepCell(c, heading);
    if (!freeCell(map, c)) {
      break;
    }
    ++n;
  }
  return n;
}

/// "" when a first step (turn −1, 0 or +1 into a free on-map cell) exists from `c`, else why
/// not: each of the three cells and what is wrong with it.
std::string firstStepProblem(const PlanningMap& map, geometry::Cell c, int heading) {
  std::string why;
  for (const Turn t : {-1, 0, 1}) {
    const geometry::Cell n = stepCell(c, turnedHeading(heading, t));
    if (freeCell(map, n)) {
      return "";
    }
    why += (why.empty() ? "" : ", ") + cellText(n) +
           (map.prior.spec().contains(n) ? " is an obstacle" : " is off the map");
  }
  return why;
}

// Stream ids for mixSeed: each random process has its own engine, so changing one (e.g. the
// number of targets) does not shift the others.
constexpr std::uint64_t kTargetStream = 1;
constexpr std::uint64_t kSensorStream = 2;
constexpr std::uint64_t kFaultStream = 3;
constexpr std::uint64_t kUavStreamBase = 100;

}  // namespace

// ---------------------------------------------------------------------------------------------
// Validation and start placement

void validateMission(const MissionConfig& config,
                     const PlanningMap& map,
                     const std::string& source,
                     int parallel_runs) {
  validateConfig(config, source);
  const geometry::GridSpec& spec = map.prior.spec();
  if (spec.rows <= 0 || spec.cols <= 0 || !(spec.cell_size > 0.0)) {
    throw InputError(source, "the planning map is empty or has no cell size");
  }
  if (map.obstacle.spec().rows != spec.rows || map.obstacle.spec().cols != spec.cols) {
    throw InputError(source, "the planning map's obstacle band differs in size from its prior");
  }
  int enterable = 0;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const float p = map.prior(r, c);
      if (!(p >= 0.0F && p <= 1.0F)) {
        throw InputError(source, "the planning map's prior at cell " + cellText({r, c}) + " is " +
                                     num(p) + ", outside [0, 1]");
      }
      enterable += map.obstacle(r, c) == 0 ? 1 : 0;
    }
  }
  if (enterable == 0) {
    throw InputError(source, "the planning map has no enterable (non-obstacle) cell");
  }
  if (config.duration_steps) {
    const double t = missionDurationS(config, spec);
    if (t > config.endurance_s) {
      throw InputError(source,
                       "key 'mission.duration_steps' (" + std::to_string(*config.duration_steps) +
                           " steps = " + num(t / 60.0) + " min) exceeds the endurance " +
                           "'fleet.endurance_h' (" + num(config.endurance_s / 3600.0) + " h)");
    }
  }
  const double margin =
      config.separation_m + 2.0 * std::sqrt(2.0) * config.planner.steps_per_cycle * spec.cell_size;
  if (config.uav_count > 1 && config.comm_range_m < margin) {  // one UAV meets nobody
    throw InputError(source, "key 'mission.comm_range_m' (d_2 = " + num(config.comm_range_m) +
                                 " m) must be at least separation_m + 2*sqrt(2)*steps_per_cycle*"
                                 "cell_size = " +
                                 num(margin) +
                                 " m, so UAVs out of range cannot close to d_1 within a cycle");
  }
  for (std::size_t i = 0; i < config.starts.size(); ++i) {
    const geometry::Cell c = config.starts[i];
    const std::string key = "fleet.starts[" + std::to_string(i) + "]";
    if (!spec.contains(c)) {
      throw InputError(source, "key '" + key + "' = " + cellText(c) + " is off the map (rows 0.." +
                                   std::to_string(spec.rows - 1) + ", cols 0.." +
                                   std::to_string(spec.cols - 1) + ")");
    }
    if (map.obstacle(c) != 0) {
      throw InputError(source, "key '" + key + "' = " + cellText(c) + " is inside an obstacle");
    }
    const std::string stuck = firstStepProblem(map, c, config.start_heading);
    if (!stuck.empty()) {
      throw InputError(source, "key '" + key + "' = " + cellText(c) +
                                   " has no feasible first step with 'fleet.start_heading_deg' = " +
                                   std::to_string(45 * config.start_heading) + " (a step turns " +
                                   "-45, 0 or +45 deg): " + stuck +
                                   "; choose another cell or heading");
    }
    for (std::size_t j = 0; j < i; ++j) {
      const double d =
          (geometry::cellCenter(spec, c) - geometry::cellCenter(spec, config.starts[j])).norm();
      if (d < config.separation_m) {
        throw InputError(source, "key '" + key + "' = " + cellText(c) + " is " + num(d) +
                                     " m from fleet.starts[" + std::to_string(j) +
                                     "], closer than 'mission.separation_m' (" +
                                     num(config.separation_m) + " m)");
      }
    }
  }
  if (config.altitude_reference == AltitudeReference::Amsl) {
    // The planner does not steer around terrain: an AMSL mission has to clear the highest
    // ground it may fly over, i.e. of every enterable cell.
    if (const std::optional<EnterableGround> ground = enterableGround(map)) {
      const double need = ground->highest_m + config.terrain_margin_m;
      if (config.altitude_m < need) {
        std::ostringstream s;
        s << std::fixed << std::setprecision(1) << "key 'fleet.altitude_m' (" << config.altitude_m
          << " m AMSL) is below the highest ground of the enterable cells ("
          << ground->highest_m << " m at cell " << cellText(ground->highest_cell)
          << ") + 'fleet.terrain_margin_m' (" << config.terrain_margin_m << " m) = " << need
          << " m; the planner does not steer around terrain, so raise the altitude or use "
             "'fleet.altitude_reference: agl'";
        throw InputError(source, s.str());
      }
    }
  }
  if (config.base_xy && !geometry::cellAt(spec, *config.base_xy)) {
    throw InputError(source, "key 'fleet.base_xy' = [" + num(config.base_xy->x()) + ", " +
                                 num(config.base_xy->y()) + "] is off the map (x " +
                                 num(spec.minX()) + ".." + num(spec.maxX()) + ", y " +
                                 num(spec.minY()) + ".." + num(spec.maxY()) + ")");
  }
  (void)startCells(config, map, source);
  checkPlanningMemory(config, map, source, parallel_runs);
}

std::vector<geometry::Cell> startCells(const MissionConfig& config,
                                       const PlanningMap& map,
                                       const std::string& source) {
  if (!config.starts.empty()) {
    return config.starts;
  }
  const geometry::GridSpec& spec = map.prior.spec();
  const Eigen::Vector2d base = config.base_xy.value_or(
      Eigen::Vector2d(0.5 * (spec.minX() + spec.maxX()), 0.5 * (spec.minY() + spec.maxY())));
  struct Candidate {
    double d2;
    geometry::Cell cell;
  };
  std::vector<Candidate> candidates;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      if (map.obstacle(r, c) == 0 &&
          clearRun(map, {r, c}, config.start_heading, kStartRunSteps) == kStartRunSteps) {
        candidates.push_back({(geometry::cellCenter(spec, {r, c}) - base).squaredNorm(), {r, c}});
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.d2 != b.d2) {
      return a.d2 < b.d2;
    }
    return a.cell.row != b.cell.row ? a.cell.row < b.cell.row : a.cell.col < b.cell.col;
  });
  std::vector<geometry::Cell> chosen;
  for (const auto& cand : candidates) {
    const Eigen::Vector2d p = geometry::cellCenter(spec, cand.cell);
    bool ok = true;
    for (const auto& c : chosen) {
      if ((geometry::cellCenter(spec, c) - p).norm() < config.separation_m) {
        ok = false;
        break;
      }
    }
    if (ok) {
      chosen.push_back(cand.cell);
      if (static_cast<int>(chosen.size()) == config.uav_count) {
        return chosen;
      }
    }
  }
  throw InputError(source, "key 'fleet.base_xy': cannot place " + std::to_string(config.uav_count) +
                               " UAVs on free cells at least 'mission.separation_m' apart with " +
                               std::to_string(kStartRunSteps) + " free cells straight ahead " +
                               "along 'fleet.start_heading_deg'");
}

std::string startPlacementNote(const MissionConfig& config, const PlanningMap& map) {
  if (!config.starts.empty() || config.uav_count < 1) {
    return "";
  }
  const geometry::GridSpec& spec = map.prior.spec();
  const Eigen::Vector2d base = config.base_xy.value_or(
      Eigen::Vector2d(0.5 * (spec.minX() + spec.maxX()), 0.5 * (spec.minY() + spec.maxY())));
  const geometry::Cell first = startCells(config, map, "mission").front();
  const double d = (geometry::cellCenter(spec, first) - base).norm();
  const auto base_cell = geometry::cellAt(spec, base);
  const bool in_obstacle = base_cell && map.obstacle(*base_cell) != 0;
  const double far_m = std::max(config.separation_m, 2.0 * spec.cell_size);
  if (!in_obstacle && d <= far_m) {
    return "";
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(0);
  if (config.base_xy) {
    s << "'fleet.base_xy' [" << base.x() << ", " << base.y() << "]";
  } else {
    s << "the map centre (fleet.base_xy unset)";
  }
  s << (in_obstacle ? " lies in an obstacle / no-fly cell"
                    : " has no start cell near it with " + std::to_string(kStartRunSteps) +
                          " free cells straight ahead")
    << "; the first UAV starts " << std::setprecision(2) << d / 1000.0 << " km from it, at cell "
    << cellText(first);
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// The coordinator

struct DmpcCoordinator::Impl {
  struct Uav {
    int id = 1;
    Pose pose;
    bool flying = true;  // neither faulty nor done
    bool faulty = false;
    bool stopped_early = false;
    double fail_t = std::numeric_limits<double>::infinity();
    std::vector<TrackPoint> track;
    TimedPath track_path;    // track as timed points (for neighbours)
    std::vector<Turn> plan;  // remaining planned turns after the executed steps
    std::vector<Pose> future;
    Rng rng;
  };

  const PlanningMap& map;
  MissionConfig config;
  geometry::GridSpec spec;
  double duration_s = 0.0;
  FootprintShape shape;
  FootprintTables tables;
  WorldModel world;
  std::vector<Uav> uavs;
  std::vector<int> target_at;  // per cell: index into targets + 1, 0 = none
  std::vector<TargetResult> targets;
  Rng sensor_rng;
  int true_detections = 0;
  int false_alarms = 0;
  Timing timing;
  std::unique_ptr<VisibilityCache> visibility;  // terrain occlusion; null = all cells seen
  std::int64_t frame_cells = 0;
  std::int64_t hidden_frame_cells = 0;

  Impl(const PlanningMap& m, const MissionConfig& c) : map(m), config(c), spec(m.prior.spec()) {}

  TrackPoint trackPoint(const Pose& p) const {
    return {p.cell, p.heading, p.time_s, geometry::cellCenter(spec, p.cell)};
  }

  void drawTargets() {
    Rng rng(mixSeed(config.seed, kTargetStream));
    const int n = static_cast<int>(spec.cellCount());
    std::vector<double> w(static_cast<std::size_t>(n), 0.0);
    for (int i = 0; i < n; ++i) {
      w[static_cast<std::size_t>(i)] = world.enterableIndex(i) ? world.priorAt(i) : 0.0;
    }
    target_at.assign(static_cast<std::size_t>(n), 0);
    for (int k = 0; k < config.target_count; ++k) {
      double total = 0.0;
      for (double v : w) {
        total += v;
      }
      if (!(total > 0.0)) {
        break;  // fewer cells with p > 0 than targets: the rest cannot be placed
      }
      const double u = uniform01(rng) * total;
      double acc = 0.0;
      int pick = -1;
      for (int i = 0; i < n; ++i) {
        if (w[static_cast<std::size_t>(i)] <= 0.0) {
          continue;
        }
        acc += w[static_cast<std::size_t>(i)];
        pick = i;
        if (u < acc) {
          break;
        }
      }
      w[static_cast<std::size_t>(pick)] = 0.0;  // at most one target per cell
      TargetResult t;
      t.cell = {pick / spec.cols, pick % spec.cols};
      t.xy = geometry::cellCenter(spec, t.cell);
      targets.push_back(t);
      target_at[static_cast<std::size_t>(pick)] = static_cast<int>(targets.size());
    }
  }

  /// One sensor frame at `pose`: every enterable footprint cell gets a simulated report and a
  /// Bayes update from that report (never from the truth).
  void observeFrame(const Uav& u, const Pose& pose) {
    const auto t0 = Clock::now();
    const int rows = spec.rows;
    const int cols = spec.cols;
    const DetectionModel& dm = world.detectionModel();
    for (const Offset o : tables.footprint(pose.heading)) {
      const int r = pose.cell.row + o.drow;
      const int c = pose.cell.col + o.dcol;
      if (r < 0 || r >= rows || c < 0 || c >= cols) {
        continue;
      }
      const int i = r * cols + c;
      if (!world.enterableIndex(i)) {
        continue;
      }
      ++frame_cells;
      if (visibility && !visibility->visible(pose.cell, {r, c})) {
        ++hidden_frame_cells;  // in the footprint but hidden by terrain: not observed
        continue;
      }
      const int target = target_at[static_cast<std::size_t>(i)];
      const double draw = uniform01(sensor_rng);
      const bool detected = target > 0 ? draw < dm.p_d : draw < dm.p_fa;
      world.observe({r, c}, detected);
      if (detected && target > 0) {
        ++true_detections;
        TargetResult& t = targets[static_cast<std::size_t>(target - 1)];
        if (!t.found) {
          t.found = true;
          t.first_detection_s = pose.time_s;
          t.found_by = u.id;
        }
      } else if (detected) {
        ++false_alarms;
      }
    }
    timing.map_update_ms += msSince(t0);
  }

  void appendPose(Uav& u, const Pose& p) {
    u.pose = p;
    u.track.push_back(trackPoint(p));
    u.track_path.push_back({p.time_s, u.track.back().xy.x(), u.track.back().xy.y()});
    observeFrame(u, p);
  }

  /// Poses of `plan` from `start`, stopping at the mission end or the first unenterable cell.
  std::vector<Pose> rollout(const Pose& start, const std::vector<Turn>& plan) const {
    std::vector<Pose> out;
    Pose p = start;
    for (const Turn t : plan) {
      const Pose next = stepPose(p, t, spec.cell_size, config.speed_mps);
      if (next.time_s > duration_s || !world.enterable(next.cell)) {
        break;
      }
      out.push_back(next);
      p = next;
    }
    return out;
  }

  void fillNeighbour(const Uav& other, double t_now, NeighbourPlan& out) const {
    out.uav_id = other.id;
    out.path.clear();
    out.planned_poses.clear();
    const TimedPath& tp = other.track_path;
    auto it = std::upper_bound(tp.begin(), tp.end(), t_now,
                               [](double v, const TimedPoint& p) { return v < p.t; });
    std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - tp.begin()) - 1));
    out.path.assign(tp.begin() + static_cast<std::ptrdiff_t>(k), tp.end());
    if (other.flying) {
      for (const Pose& p : other.future) {
        const Eigen::Vector2d xy = geometry::cellCenter(spec, p.cell);
        out.path.push_back({p.time_s, xy.x(), xy.y()});
      }
      out.planned_poses = other.future;
    }
  }

  MissionResult run(const ProgressCallback& progress) {
    const auto t_mission = Clock::now();
    validateMission(config, map, "mission");
    duration_s = missionDurationS(config, spec);
    shape = footprintShape(config, map);
    tables = FootprintTables(shape, spec.cell_size);
    if (config.occlusion && map.line_of_sight) {
      const int reach = static_cast<int>(std::ceil(tables.maxReach() / spec.cell_size)) + 1;
      visibility = std::make_unique<VisibilityCache>(map.line_of_sight, spec, reach);
    }
    world = WorldModel(map.prior, map.obstacle, config.detection);
    sensor_rng = Rng(mixSeed(config.seed, kSensorStream));
    drawTargets();
    Rng fault_rng(mixSeed(config.seed, kFaultStream));
    const std::vector<double> fail_t = failureTimes(config, duration_s, fault_rng);
    const std::vector<geometry::Cell> starts = startCells(config, map, "mission");

    const int n = config.uav_count;
    const int L = config.planner.horizon;
    uavs.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      Uav& u = uavs[static_cast<std::size_t>(i)];
      u.id = i + 1;
      u.fail_t = fail_t[static_cast<std::size_t>(i)];
      u.rng = Rng(mixSeed(config.seed, kUavStreamBase + static_cast<std::uint64_t>(i)));
      u.plan.assign(static_cast<std::size_t>(L), 0);
      if (u.fail_t <= 0.0) {
        u.flying = false;
        u.faulty = true;
        continue;  // failed before take-off: no track at all
      }
      appendPose(u, Pose{starts[static_cast<std::size_t>(i)], config.start_heading, 0.0});
    }
    for (auto& u : uavs) {
      if (u.flying) {
        u.future = rollout(u.pose, u.plan);
      }
    }

    RewardParams rp;
    rp.separation_m = config.separation_m;
    rp.comm_range_m = config.comm_range_m;
    rp.threshold = config.high_probability_threshold;
    rp.speed_mps = config.speed_mps;
    rp.end_time_s = duration_s;
    rp.horizon = L;
    rp.inside = config.planner.weights_inside;
    rp.outside = config.planner.weights_outside;
    rp.visibility = visibility.get();
    RewardEvaluator evaluator(world, tables, rp);
    PlannerSetup setup;
    setup.map = &map;
    setup.world = &world;
    setup.tables = &tables;
    setup.config = &config;
    setup.reward = rp;
    setup.starts = starts;
    setup.duration_s = duration_s;
    const std::unique_ptr<TurnPlanner> turn_planner = plannerEntry(config.planner.kind).make(setup);

    std::vector<NeighbourPlan> scratch(static_cast<std::size_t>(n));
    std::vector<const NeighbourPlan*> neighbours;
    std::vector<double> cycle_ms;
    const double straight_s = straightStepS(config, spec);
    int calls_since_progress = 0;

    while (true) {
      Uav* cur = nullptr;
      for (auto& u : uavs) {
        if (u.flying && (cur == nullptr || u.pose.time_s < cur->pose.time_s)) {
          cur = &u;
        }
      }
      if (cur == nullptr) {
        break;
      }
      Uav& u = *cur;
      const double now = u.pose.time_s;
      if (u.fail_t <= now) {
        u.flying = false;
        u.faulty = true;
        continue;
      }
      if (now + straight_s > duration_s * (1.0 + 1e-12)) {
        u.flying = false;  // no further step fits into the mission
        continue;
      }

      // Neighbours: the other non-faulty UAVs within d_2 now (their clocks are ≥ now).
      neighbours.clear();
      bool others_working = false;
      const Eigen::Vector2d here = u.track.back().xy;
      for (std::size_t j = 0; j < uavs.size(); ++j) {
        const Uav& o = uavs[j];
        if (&o == &u || o.faulty || o.track.empty()) {
          continue;
        }
        others_working = others_working || o.flying;
        if ((positionAt(o.track_path, now) - here).norm() <= config.comm_range_m) {
          fillNeighbour(o, now, scratch[j]);
          neighbours.push_back(&scratch[j]);
        }
      }

      // The per-UAV optimizer (DEROA: DE with the warm start "keep straight" and the
      // previous plan shifted; or a baseline) on the shared reward.
      const auto t_plan = Clock::now();
      evaluator.begin(u.pose, neighbours, others_working);
      TimedReward reward(evaluator);
      PlanRequest request;
      request.uav_index = u.id - 1;
      request.pose = u.pose;
      request.previous = &u.plan;
      request.neighbours = &neighbours;
      request.others_working = others_working;
      request.reward = &reward;
      const PlanChoice best = turn_planner->plan(request, u.rng);
      const double reward_ms = best.reward_ms;
      const double plan_ms = msSince(t_plan);
      cycle_ms.push_back(plan_ms);
      timing.planning_total_ms += plan_ms;
      timing.reward_ms += reward_ms;
      timing.de_ms += plan_ms - reward_ms;
      timing.reward_evaluations += best.evaluations;
      timing.cache_hits += best.cache_hits;
      ++timing.planning_calls;

      // Execute up to steps_per_cycle steps; each is re-checked (map, obstacles, d_1).
      std::vector<Turn> chosen = best.turns;
      int executed = 0;
      bool ended = false;
      auto tryStep = [&](Turn turn) {
        const Pose next = stepPose(u.pose, turn, spec.cell_size, config.speed_mps);
        if (next.time_s > duration_s) {
          ended = true;
          return false;
        }
        if (next.time_s > u.fail_t) {
          u.flying = false;
          u.faulty = true;
          ended = true;
          return false;
        }
        if (!evaluator.stepFeasible(u.pose, turn)) {
          return false;
        }
        appendPose(u, next);
        return true;
      };
      for (int k = 0; k < config.planner.steps_per_cycle && k < L; ++k) {
        if (!tryStep(chosen[static_cast<std::size_t>(k)])) {
          break;
        }
        ++executed;
      }
      if (executed == 0 && !ended) {
        // The best plan cannot even start: take any feasible single step instead.
        for (const Turn turn : {0, -1, 1}) {
          if (tryStep(turn)) {
            chosen.assign(static_cast<std::size_t>(L), 0);
            chosen[0] = turn;
            executed = 1;
            break;
          }
          if (ended) {
            break;
          }
        }
        if (executed == 0 && !ended) {
          u.flying = false;
          u.stopped_early = true;  // boxed in: no feasible step exists
        }
      }
      if (ended && u.flying && !u.faulty) {
        u.flying = false;  // the next step would pass the mission end
      }
      u.plan.assign(static_cast<std::size_t>(L), 0);
      std::copy(chosen.begin() + executed, chosen.end(), u.plan.begin());
      u.future = u.flying ? rollout(u.pose, u.plan) : std::vector<Pose>{};

      if (progress && ++calls_since_progress >= 200) {
        calls_since_progress = 0;
        Progress pr;
        pr.duration_s = duration_s;
        pr.time_s = duration_s;
        for (const auto& o : uavs) {
          if (o.flying) {
            ++pr.working_uavs;
            pr.time_s = std::min(pr.time_s, o.pose.time_s);
          }
        }
        progress(pr);
      }
    }

    MissionResult result;
    result.config = config;
    result.spec = spec;
    result.duration_s = duration_s;
    result.footprint = shape;
    for (const auto& u : uavs) {
      UavResult r;
      r.id = u.id;
      const bool faulty = u.faulty || u.fail_t <= duration_s;
      r.status = faulty ? UavStatus::Faulty : UavStatus::Working;
      if (faulty) {
        r.failure_time_s = u.fail_t;
      }
      r.track = u.track;
      r.stopped_early = u.stopped_early;
      for (std::size_t k = 1; k < r.track.size(); ++k) {
        r.path_length_m += stepLength(r.track[k].heading, spec.cell_size);
      }
      SimplifiedPath s = simplifyTrack(r.track, map.obstacle, map.obstacles);
      r.waypoints = std::move(s.waypoints);
      followTerrain(r.waypoints, map.elevation, terrainFollowingM(config));
      attachGround(r.waypoints, map.elevation);
      r.turns_before = s.turns_before;
      r.turns_after = s.turns_after;
      result.uavs.push_back(std::move(r));
    }
    result.posterior = world.posterior();
    result.looks = world.lookCounts();
    result.targets = targets;
    computeMetrics(result, map, tables, visibility.get());
    result.metrics.occlusion_modelled = visibility != nullptr;
    result.metrics.frame_cells = frame_cells;
    result.metrics.hidden_frame_cells = hidden_frame_cells;
    result.metrics.visibility_rays = visibility ? visibility->rayCasts() : 0;
    result.metrics.true_detections = true_detections;
    result.metrics.false_alarms = false_alarms;

    std::sort(cycle_ms.begin(), cycle_ms.end());
    if (!cycle_ms.empty()) {
      const std::size_t mid = cycle_ms.size() / 2;
      timing.cycle_median_ms =
          cycle_ms.size() % 2 == 1 ? cycle_ms[mid] : 0.5 * (cycle_ms[mid - 1] + cycle_ms[mid]);
      timing.cycle_max_ms = cycle_ms.back();
    }
    timing.mission_ms = msSince(t_mission);
    result.metrics.timing = timing;
    if (progress) {
      progress(Progress{duration_s, duration_s, 0});
    }
    return result;
  }
};

DmpcCoordinator::DmpcCoordinator(const PlanningMap& map, const MissionConfig& config)
    : impl_(std::make_unique<Impl>(map, config)) {}

DmpcCoordinator::~DmpcCoordinator() = default;

MissionResult DmpcCoordinator::run(const ProgressCallback& progress) {
  return impl_->run(progress);
}

}  // namespace deroa::planner
