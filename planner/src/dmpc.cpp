// SPDX-License-Identifier: MIT
#include "deroa/planner/dmpc.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "deroa/planner/faults.hpp"
#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/metrics.hpp"
#include "deroa/planner/planner_registry.hpp"
#include "deroa/planner/return_field.hpp"
#include "deroa/planner/reward.hpp"
#include "deroa/planner/rng.hpp"
#include "deroa/planner/sensor_frame.hpp"
#include "deroa/planner/simplify.hpp"
#include "deroa/planner/turn_planner.hpp"

namespace deroa::planner {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t mid = v.size() / 2;
  return v.size() % 2 == 1 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
}

}  // namespace

struct DmpcCoordinator::Impl {
  /// What the UAVs of one group share: their config (groupConfig), step timing, footprint
  /// tables, and the reward and planner built on them.
  struct Vehicle {
    MissionConfig config;
    StepTiming timing;
    FootprintTables tables;
    std::unique_ptr<RewardEvaluator> evaluator;
    std::unique_ptr<TimedReward> reward;
    std::unique_ptr<TurnPlanner> planner;
    bool cooperative = false;  // its planner plans inside the allocation
  };

  struct Uav {
    int id = 1;
    int group = 0;
    Pose pose;
    int sortie = 1;
    double sortie_start_s = 0.0;              // take-off time of the current sortie
    std::shared_ptr<const ReturnField> home;  // fleet.return_to_base: the way back
    bool flying = true;                       // neither faulty nor done
    bool faulty = false;
    bool landed = false;  // reported landed before a re-plan
    bool stopped_early = false;
    double fail_t = std::numeric_limits<double>::infinity();
    std::vector<TrackPoint> track;
    TimedPath track_path;    // track as timed points (for neighbours)
    std::vector<Turn> plan;  // remaining planned turns after the executed steps
    std::vector<Pose> future;
    // What `future` will observe, made when a neighbour first needs it (so that line of sight
    // is asked for the same cells as when every neighbour computed it) and shared until the
    // UAV plans again; null until then.
    std::shared_ptr<const PlannedFootprints> future_footprints;
    Rng rng;
  };

  const MissionSetup& setup;
  const PlanningMap& map;
  const MissionConfig& config;
  ObservationSource& observations;
  geometry::GridSpec spec;
  std::vector<Vehicle> vehicles;  // one per group
  WorldModel world;
  BeliefForecast forecast;  // moving targets or the pos objective: the map ahead
  int forecast_frames = 0;  // frames a plan's steps may fall in
  int forecast_reach = 0;   // cells a plan's footprints may reach from its start [Chebyshev]
  std::vector<Uav> uavs;
  Timing timing;
  std::vector<double> cycle_ms;
  std::unique_ptr<VisibilityCache> visibility;   // terrain occlusion; null = all cells seen
  std::unique_ptr<SearchAllocation> allocation;  // cooperative planners only
  double next_allocation_s = 0.0;
  bool fleet_changed = false;  // a UAV failed since the last allocation
  std::vector<int> calls_since_refresh;
  std::int64_t frame_cells = 0;
  std::int64_t hidden_frame_cells = 0;
  std::vector<double> pos_gain_per_minute;  // MissionResult::pos_gain_per_minute
  std::vector<double> miss_power;           // (1 − P_d)^n by n, grown on demand

  Impl(const MissionSetup& s, ObservationSource& o)
      : setup(s), map(*s.map), config(s.config), observations(o), spec(s.map->prior.spec()) {}

  Vehicle& vehicle(const Uav& u) { return vehicles[static_cast<std::size_t>(u.group)]; }
  const Vehicle& vehicle(const Uav& u) const { return vehicles[static_cast<std::size_t>(u.group)]; }

  TrackPoint trackPoint(const Uav& u, const Pose& p, bool sensing) const {
    return {p.cell, p.heading, p.time_s, geometry::cellCenter(spec, p.cell), u.sortie, sensing};
  }

  // --- set-up -------------------------------------------------------------------------------

  /// Sensor tables, line of sight, the shared map and the fleet at its start cells.
  void setUp() {
    double max_reach_m = 0.0;
    for (int g = 0; g < groupCount(config); ++g) {
      Vehicle v;
      v.config = groupConfig(config, g);
      v.timing = stepTiming(v.config, spec);
      v.tables = FootprintTables(setup.footprints[static_cast<std::size_t>(g)], spec.cell_size,
                                 v.config.turns);
      max_reach_m = std::max(max_reach_m, v.tables.maxReach());
      vehicles.push_back(std::move(v));
    }
    if (config.occlusion && map.line_of_sight) {
      const int reach = static_cast<int>(std::ceil(max_reach_m / spec.cell_size)) + 1;
      visibility = std::make_unique<VisibilityCache>(map.line_of_sight, spec, reach);
    }
    // One field per home cell: UAVs of a base with d_1 = 0 share it.
    std::map<std::pair<int, int>, std::shared_ptr<const ReturnField>> fields;
    world = WorldModel(map.prior, map.obstacle, config.detection);
    world.setMotion(setup.motion, setup.belief_step);
    if (!setup.earlier_looks.empty()) world.markSeenBefore(setup.earlier_looks);
    pos_gain_per_minute.assign(
        static_cast<std::size_t>(std::max(1.0, std::ceil(setup.duration_s / 60.0))), 0.0);
    Rng fault_rng(mixSeed(config.seed, kFaultStream));
    const std::vector<double> fail_t = failureTimes(config, setup.duration_s, fault_rng);
    uavs.resize(static_cast<std::size_t>(config.uav_count));
    for (std::size_t i = 0; i < uavs.size(); ++i) {
      Uav& u = uavs[i];
      u.id = static_cast<int>(i) + 1;
      u.group = groupOfUav(config, static_cast<int>(i));
      if (config.return_to_base) {
        const geometry::Cell home = setup.homes[i];
        auto& field = fields[{home.row, home.col}];
        if (!field) {
          field = std::make_shared<const ReturnField>(map.obstacle, home, config.step_time);
        }
        u.home = field;
      }
      u.fail_t = fail_t[i];
      u.rng = Rng(mixSeed(config.seed, kUavStreamBase + static_cast<std::uint64_t>(i)));
      u.plan.assign(static_cast<std::size_t>(config.planner.horizon), 0);
      if (!setup.initial.empty()) {
        const UavStart& s = setup.initial[i];
        if (s.status != UavStatus::Working) {
          u.flying = false;  // lost or landed before the re-plan: no track
          u.faulty = s.status == UavStatus::Faulty;
          u.landed = s.status == UavStatus::Landed;
          if (u.faulty) u.fail_t = s.status_time_s.value_or(s.pose.time_s);
          continue;
        }
        appendPose(u, s.pose, false);  // its last report is already in the map
        continue;
      }
      if (u.fail_t <= 0.0) {
        u.flying = false;
        u.faulty = true;
        continue;  // failed before take-off: no track at all
      }
      appendPose(u, Pose{setup.starts[i], config.start_heading, 0.0});
    }
    for (auto& u : uavs) {
      if (u.flying) {
        share(u, rollout(u, u.plan));
      }
    }
  }

  /// `future` becomes the plan `u` shares with its neighbours.
  static void share(Uav& u, std::vector<Pose> future) {
    u.future = std::move(future);
    u.future_footprints.reset();
  }

  // --- sensing ------------------------------------------------------------------------------

  /// One sensor frame at `pose`: every enterable footprint cell in line of sight gets a report
  /// from the observation source and the Bayes update of that report.
  void observeFrame(const Uav& u, const Pose& pose) {
    const auto t0 = Clock::now();
    world.advanceTo(pose.time_s);
    const std::size_t minute = minuteOf(pose.time_s, pos_gain_per_minute.size());
    const FrameCount count = forEachObservedCell(
        world, vehicle(u).tables, visibility.get(), pose, [&](geometry::Cell c, int i) {
          pos_gain_per_minute[minute] +=
              map.prior(c) * config.detection.p_d * missPower(world.looksAt(i));
          world.observe(c, observations.report(c, i, u.id, pose.time_s));
        });
    frame_cells += count.enterable;
    hidden_frame_cells += count.hidden;
    timing.map_update_ms += msSince(t0);
  }

  /// (1 − P_d)^n: the chance that n earlier looks all missed a target in the cell.
  double missPower(int n) {
    while (static_cast<int>(miss_power.size()) <= n) {
      miss_power.push_back(miss_power.empty() ? 1.0
                                              : miss_power.back() * (1.0 - config.detection.p_d));
    }
    return miss_power[static_cast<std::size_t>(n)];
  }

  void appendPose(Uav& u, const Pose& p, bool observe = true) {
    u.pose = p;
    u.track.push_back(trackPoint(u, p, observe || u.track.empty() || p.time_s <= setup.duration_s));
    u.track_path.push_back({p.time_s, u.track.back().xy.x(), u.track.back().xy.y()});
    if (observe) observeFrame(u, p);
  }

  // --- return to base -----------------------------------------------------------------------

  /// Time to fly home from `c` at the UAV's speed [s].
  double homeS(const Uav& u, geometry::Cell c) const {
    return u.home->distance(c) * spec.cell_size / vehicle(u).config.speed_mps;
  }

  /// Whether `u` may be at `next` and still come home within its endurance less the reserve.
  bool keepsWayHome(const Uav& u, const Pose& next) const {
    if (!u.home) return true;
    const MissionConfig& v = vehicle(u).config;
    return next.time_s - u.sortie_start_s + homeS(u, next.cell) <= v.endurance_s - v.reserve_s;
  }

  /// Flies `u` home down its return field, sensing while the mission lasts, and lands it; then
  /// it takes off again after the turnaround if the mission leaves time for a sortie worth
  /// flying (out and back at least one step), or stays down.
  void flyHome(Uav& u) {
    const Vehicle& v = vehicle(u);
    const std::size_t n = u.track.size();
    const bool just_took_off = n == 1 || u.track[n - 2].sortie != u.sortie;
    if (just_took_off && u.pose.cell == u.home->home()) {
      // Boxed in at home before its first step (by neighbours): it stays down, as a UAV
      // without a feasible step does (taking off again at once would never end).
      u.flying = false;
      u.stopped_early = true;
      return;
    }
    while (const std::optional<int> h = u.home->headingHome(u.pose.cell)) {
      Pose next;
      next.heading = *h;
      next.cell = {u.pose.cell.row + kHeadingDRow[*h], u.pose.cell.col + kHeadingDCol[*h]};
      next.time_s = u.pose.time_s + v.timing.seconds(*h);
      if (next.time_s > u.fail_t) {
        u.flying = false;
        u.faulty = true;
        fleet_changed = true;
        return;
      }
      appendPose(u, next, next.time_s <= setup.duration_s);
    }
    if (u.pose.cell != u.home->home()) {
      u.flying = false;  // no way home from here (a re-plan from a cell cut off): it stays put
      return;
    }
    const double takeoff_s = u.pose.time_s + v.config.turnaround_s;
    const double sortie_min_s = 2.0 * std::sqrt(2.0) * straightStepS(v.config, spec);
    if (takeoff_s + sortie_min_s > setup.duration_s || takeoff_s >= u.fail_t) {
      u.flying = false;  // landed for good
      return;
    }
    ++u.sortie;
    u.sortie_start_s = takeoff_s;
    appendPose(u, Pose{u.home->home(), config.start_heading, takeoff_s});
    u.plan.assign(static_cast<std::size_t>(config.planner.horizon), 0);
  }

  // --- the event loop -----------------------------------------------------------------------

  /// Poses of `plan` from `u`'s pose, stopping at the mission end or the first unenterable cell.
  std::vector<Pose> rollout(const Uav& u, const std::vector<Turn>& plan) const {
    std::vector<Pose> out;
    Pose p = u.pose;
    for (const Turn t : plan) {
      const Pose next = stepPose(p, t, vehicle(u).timing);
      if (next.time_s > setup.duration_s || !world.enterable(next.cell)) {
        break;
      }
      out.push_back(next);
      p = next;
    }
    return out;
  }

  void fillNeighbour(Uav& other, double t_now, NeighbourPlan& out) const {
    out.uav_id = other.id;
    out.path.clear();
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
      if (!other.future_footprints) {
        other.future_footprints = std::make_shared<const PlannedFootprints>(
            plannedFootprints(other.future, vehicle(other).tables, spec, visibility.get()));
      }
      out.planned = other.future_footprints;
    } else {
      out.planned.reset();
    }
  }

  /// The flying UAV with the earliest clock (ties: lower id), or null when none flies.
  Uav* nextUav() {
    Uav* cur = nullptr;
    for (auto& u : uavs) {
      if (u.flying && (cur == nullptr || u.pose.time_s < cur->pose.time_s)) {
        cur = &u;
      }
    }
    return cur;
  }

  /// The other non-faulty UAVs within d_2 of `u` now (their clocks are ≥ now), into `scratch`;
  /// whether any other UAV still flies.
  bool neighboursOf(const Uav& u, std::vector<NeighbourPlan>& scratch,
                    std::vector<const NeighbourPlan*>& neighbours) {
    neighbours.clear();
    bool others_working = false;
    const double now = u.pose.time_s;
    const Eigen::Vector2d here = u.track.back().xy;
    for (std::size_t j = 0; j < uavs.size(); ++j) {
      Uav& o = uavs[j];
      if (&o == &u || o.faulty || o.track.empty()) {
        continue;
      }
      others_working = others_working || o.flying;
      if ((positionAt(o.track_path, now) - here).norm() <= config.comm_range_m) {
        fillNeighbour(o, now, scratch[j]);
        neighbours.push_back(&scratch[j]);
      }
    }
    return others_working;
  }

  // --- cooperative allocation ---------------------------------------------------------------

  /// The shares of the flying UAVs; `keep` grows each UAV's share from its previous one.
  void allocate(bool keep) {
    std::vector<AllocatedUav> fleet;
    for (const Uav& o : uavs) {
      if (!o.flying || !vehicle(o).cooperative) continue;
      // A share grows with how fast a UAV searches: its speed times its swath.
      const MissionConfig& v = vehicle(o).config;
      const double swath_m =
          2.0 * setup.footprints[static_cast<std::size_t>(o.group)].semi_minor_m + spec.cell_size;
      fleet.push_back({o.id - 1, o.track.back().xy,
                       v.speed_mps * std::max(0.0, setup.duration_s - o.pose.time_s),
                       config.groups.empty() ? 1.0 : v.speed_mps * swath_m});
    }
    allocation->allocate(fleet, keep);
    std::fill(calls_since_refresh.begin(), calls_since_refresh.end(), 0);
    fleet_changed = false;
  }

  /// Before `u` plans: a new allocation when the period is over or the fleet changed, and its
  /// share's values re-read now and then.
  AllocationView shareOf(const Uav& u) {
    if (!allocation || !vehicle(u).cooperative) return {};
    constexpr int kRefreshEvery = 5;  // planning calls
    if (fleet_changed) {
      allocate(false);
    } else if (u.pose.time_s >= next_allocation_s) {
      allocate(true);
      next_allocation_s = u.pose.time_s + config.planner.allocation.period_min * 60.0;
    } else if (++calls_since_refresh[static_cast<std::size_t>(u.id - 1)] >= kRefreshEvery) {
      allocation->refresh(u.id - 1);
      calls_since_refresh[static_cast<std::size_t>(u.id - 1)] = 0;
    }
    return {allocation.get(), u.id - 1};
  }

  /// The planner's choice for `u` (its L turns), timed into `timing`.
  PlanChoice choose(Uav& u, const std::vector<const NeighbourPlan*>& neighbours,
                    bool others_working) {
    TurnPlanner& planner = *vehicle(u).planner;
    TimedReward& reward = *vehicle(u).reward;
    const auto t_plan = Clock::now();
    const AllocationView share = shareOf(u);
    if (reward.evaluator().params().forecast != nullptr) {
      forecast.update(world, forecast_frames, u.pose.cell, forecast_reach);
    }
    reward.evaluator().begin(u.pose, neighbours, others_working, share);
    PlanRequest request;
    request.uav_index = u.id - 1;
    request.pose = u.pose;
    request.previous = &u.plan;
    request.neighbours = &neighbours;
    request.others_working = others_working;
    request.reward = &reward;
    request.share = share;
    PlanChoice best = planner.plan(request, u.rng);
    const double plan_ms = msSince(t_plan);
    cycle_ms.push_back(plan_ms);
    timing.planning_total_ms += plan_ms;
    timing.reward_ms += best.reward_ms;
    timing.de_ms += plan_ms - best.reward_ms;
    timing.reward_evaluations += best.evaluations;
    timing.cache_hits += best.cache_hits;
    ++timing.planning_calls;
    return best;
  }

  /// Flies up to steps_per_cycle steps of `chosen`, each re-checked (map, obstacles, d_1); if
  /// the plan cannot even start, any feasible single step instead. Keeps the rest as the plan.
  void execute(Uav& u, std::vector<Turn> chosen) {
    const int L = config.planner.horizon;
    RewardEvaluator& evaluator = *vehicle(u).evaluator;
    int executed = 0;
    bool ended = false;
    bool homeward = false;  // a step would leave too little flight time to come home
    auto tryStep = [&](Turn turn) {
      const Pose next = stepPose(u.pose, turn, vehicle(u).timing);
      if (next.time_s > setup.duration_s) {
        ended = true;
        return false;
      }
      if (!keepsWayHome(u, next)) {
        homeward = true;
        return false;
      }
      if (next.time_s > u.fail_t) {
        u.flying = false;
        u.faulty = true;
        fleet_changed = true;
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
      for (const Turn turn : vehicle(u).config.turns) {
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
      if (executed == 0 && !ended && !homeward && !u.home) {
        u.flying = false;
        u.stopped_early = true;  // boxed in: no feasible step exists
      }
    }
    if (u.home && executed == 0 && u.flying && !u.faulty) {
      flyHome(u);  // the mission's end, the battery, or boxed in: home, and maybe out again
    } else if (ended && u.flying && !u.faulty) {
      u.flying = false;  // the next step would pass the mission end
    }
    u.plan.assign(static_cast<std::size_t>(L), 0);
    std::copy(chosen.begin() + executed, chosen.end(), u.plan.begin());
    share(u, u.flying ? rollout(u, u.plan) : std::vector<Pose>{});
  }

  void reportProgress(const ProgressCallback& progress) const {
    Progress pr;
    pr.duration_s = setup.duration_s;
    pr.time_s = setup.duration_s;
    for (const auto& o : uavs) {
      if (o.flying) {
        ++pr.working_uavs;
        pr.time_s = std::min(pr.time_s, o.pose.time_s);
      }
    }
    progress(pr);
  }

  /// The DMPC loop: the UAV with the earliest clock plans and flies next until none flies.
  void fly(const ProgressCallback& progress) {
    const bool detection_objective = planningObjective(config) == Objective::Pos;
    // Each group plans with its own planner (fleet.groups[i].planner, else planner.kind); the
    // allocation shares the map among the UAVs of the cooperative ones.
    bool any_cooperative = false;
    for (Vehicle& v : vehicles) {
      v.cooperative = plannerEntry(v.config.planner.kind).cooperative;
      any_cooperative = any_cooperative || v.cooperative;
    }
    // The detection objective follows the predicted mass itself (its gains are scaled by the
    // peak within reach, so every plan has a gradient towards it): no share to pull towards.
    if (any_cooperative && !detection_objective) {
      allocation = std::make_unique<SearchAllocation>(world, config.planner.allocation,
                                                      config.planner.horizon, config.seed);
      calls_since_refresh.assign(uavs.size(), 0);
    }
    const bool forecasting = world.motion() != nullptr || detection_objective;
    for (const Vehicle& v : vehicles) {
      forecast_reach =
          std::max(forecast_reach,
                   config.planner.horizon +
                       static_cast<int>(std::ceil(v.tables.maxReach() / spec.cell_size)) + 1);
      if (world.motion() != nullptr) {
        // The longest plan: L diagonal steps of the slowest vehicle.
        const double plan_s = config.planner.horizon * v.timing.seconds(1);
        forecast_frames = std::max(
            forecast_frames, static_cast<int>(std::ceil(plan_s / world.motion()->stepS())) + 1);
      }
    }
    for (std::size_t g = 0; g < vehicles.size(); ++g) {
      Vehicle& v = vehicles[g];
      RewardParams params = rewardParams(v.config, setup.duration_s, visibility.get());
      params.detection_objective = detection_objective;
      if (allocation && v.cooperative) params.attraction_weight = config.planner.allocation.weight;
      if (forecasting) params.forecast = &forecast;
      v.evaluator = std::make_unique<RewardEvaluator>(world, v.tables, params);
      v.reward = std::make_unique<TimedReward>(*v.evaluator);
      PlannerSetup planner_setup;
      planner_setup.map = &map;
      planner_setup.world = &world;
      planner_setup.tables = &v.tables;
      planner_setup.config = &v.config;
      planner_setup.reward = params;
      planner_setup.starts = setup.starts;
      planner_setup.duration_s = setup.duration_s;
      if (!config.groups.empty()) {
        for (const Uav& o : uavs) {
          if (o.group == static_cast<int>(g)) planner_setup.uavs.push_back(o.id - 1);
        }
      }
      v.planner = plannerEntry(v.config.planner.kind).make(planner_setup);
    }

    std::vector<NeighbourPlan> scratch(uavs.size());
    std::vector<const NeighbourPlan*> neighbours;
    int calls_since_progress = 0;
    while (Uav* cur = nextUav()) {
      Uav& u = *cur;
      if (u.fail_t <= u.pose.time_s) {
        u.flying = false;
        u.faulty = true;
        fleet_changed = true;
        continue;
      }
      if (u.pose.time_s + straightStepS(vehicle(u).config, spec) >
          setup.duration_s * (1.0 + 1e-12)) {
        if (u.home) {
          flyHome(u);  // the mission is over: home
        } else {
          u.flying = false;  // no further step fits into the mission
        }
        continue;
      }
      const bool others_working = neighboursOf(u, scratch, neighbours);
      const PlanChoice best = choose(u, neighbours, others_working);
      execute(u, best.turns);
      if (progress && ++calls_since_progress >= 200) {
        calls_since_progress = 0;
        reportProgress(progress);
      }
    }
  }

  // --- wrap-up ------------------------------------------------------------------------------

  /// A UAV's track, status, length and simplified, terrain-following waypoints.
  UavResult uavResult(const Uav& u) const {
    UavResult r;
    r.id = u.id;
    const bool faulty = u.faulty || u.fail_t <= setup.duration_s;
    r.status = faulty ? UavStatus::Faulty : u.landed ? UavStatus::Landed : UavStatus::Working;
    if (faulty) {
      r.failure_time_s = u.fail_t;
    }
    r.group = u.group;
    r.track = u.track;
    r.stopped_early = u.stopped_early;
    for (std::size_t k = 1; k < r.track.size(); ++k) {
      if (r.track[k].sortie != r.track[k - 1].sortie) continue;  // on the ground between them
      r.path_length_m += stepLength(r.track[k].heading, spec.cell_size);
    }
    const double follow_m = terrainFollowingM(vehicle(u).config);
    if (!u.home) {
      SimplifiedPath s = simplifyTrack(r.track, map.obstacle, map.obstacles);
      r.waypoints = std::move(s.waypoints);
      followTerrain(r.waypoints, map.elevation, follow_m);
      attachGround(r.waypoints, map.elevation);
      r.turns_before = s.turns_before;
      r.turns_after = s.turns_after;
      return r;
    }
    // Each sortie is simplified on its own: a flight from home back to it.
    for (std::size_t first = 0; first < r.track.size();) {
      std::size_t last = first;
      while (last + 1 < r.track.size() && r.track[last + 1].sortie == r.track[first].sortie) {
        ++last;
      }
      const std::vector<TrackPoint> part(r.track.begin() + static_cast<std::ptrdiff_t>(first),
                                         r.track.begin() + static_cast<std::ptrdiff_t>(last + 1));
      SimplifiedPath s = simplifyTrack(part, map.obstacle, map.obstacles);
      for (Waypoint& w : s.waypoints) w.track_index += static_cast<int>(first);
      followTerrain(s.waypoints, map.elevation, follow_m);
      attachGround(s.waypoints, map.elevation);
      Sortie sortie;
      sortie.first = static_cast<int>(first);
      sortie.last = static_cast<int>(last);
      sortie.landed = r.track[last].cell == u.home->home();
      sortie.waypoints = s.waypoints;
      r.waypoints.insert(r.waypoints.end(), s.waypoints.begin(), s.waypoints.end());
      r.turns_before += s.turns_before;
      r.turns_after += s.turns_after;
      r.sorties.push_back(std::move(sortie));
      first = last + 1;
    }
    return r;
  }

  MissionResult result(Clock::time_point t_mission) {
    MissionResult out;
    out.config = config;
    out.spec = spec;
    out.duration_s = setup.duration_s;
    out.footprint = setup.footprint;
    out.footprints = setup.footprints;
    for (const auto& u : uavs) {
      out.uavs.push_back(uavResult(u));
    }
    out.posterior = world.posterior();
    out.looks = world.lookCounts();
    const SearchOutcome found = observations.outcome();
    out.targets = found.targets;
    out.pos_gain_per_minute = pos_gain_per_minute;
    std::vector<const FootprintTables*> group_tables;
    for (const Vehicle& v : vehicles) group_tables.push_back(&v.tables);
    computeMetrics(out, map, FleetFootprints(group_tables), visibility.get(), world.motion(),
                   setup.initial.empty(), setup.belief_step);
    Metrics& m = out.metrics;
    m.occlusion_modelled = visibility != nullptr;
    m.frame_cells = frame_cells;
    m.hidden_frame_cells = hidden_frame_cells;
    m.visibility_rays = visibility ? visibility->rayCasts() : 0;
    m.true_detections = found.true_detections;
    m.false_alarms = found.false_alarms;
    if (!cycle_ms.empty()) {
      timing.cycle_median_ms = median(cycle_ms);
      timing.cycle_max_ms = *std::max_element(cycle_ms.begin(), cycle_ms.end());
    }
    timing.mission_ms = msSince(t_mission);
    m.timing = timing;
    return out;
  }

  MissionResult run(const ProgressCallback& progress) {
    const auto t_mission = Clock::now();
    setUp();
    fly(progress);
    MissionResult out = result(t_mission);
    if (progress) {
      progress(Progress{setup.duration_s, setup.duration_s, 0});
    }
    return out;
  }
};

DmpcCoordinator::DmpcCoordinator(const MissionSetup& setup, ObservationSource& observations)
    : impl_(std::make_unique<Impl>(setup, observations)) {}

DmpcCoordinator::~DmpcCoordinator() = default;

MissionResult DmpcCoordinator::run(const ProgressCallback& progress) {
  return impl_->run(progress);
}

}  // namespace deroa::planner
