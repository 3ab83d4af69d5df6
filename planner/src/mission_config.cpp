// SPDX-License-Identifier: MIT
#include "deroa/planner/mission_config.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <yaml-cpp/yaml.h>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/iso_time.hpp"
#include "deroa/geometry/yaml_section.hpp"
#include "deroa/planner/memory_budget.hpp"
#include "deroa/planner/mission_result.hpp"
#include "deroa/planner/planner_registry.hpp"

namespace deroa::planner {

namespace {

using geometry::formatNumber;
using geometry::NumberRange;
using geometry::YamlSection;

constexpr double kInf = std::numeric_limits<double>::infinity();
const NumberRange kPositive{0.0, kInf, true};
const NumberRange kNonNegative{0.0, kInf, false};
const NumberRange kUnit{0.0, 1.0, false};

void readWeights(const YamlSection& weights, const std::string& key, RewardWeights& w) {
  const YamlSection s = weights.child(key);
  s.read("communication", w.beta2, kUnit);
  s.read("energy", w.beta3, kUnit);
  s.read("coverage", w.beta4, kUnit);
  s.finish();
}

std::vector<geometry::Cell> readStarts(const YamlSection& fleet) {
  std::vector<geometry::Cell> starts;
  const YAML::Node list = fleet.get("starts");
  if (!list || list.IsNull()) return starts;
  if (!list.IsSequence()) fleet.failKey("starts", "must be a list of [row, col] cells");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node c = list[i];
    const std::string key = fleet.keyPath("starts[" + std::to_string(i) + "]");
    if (!c.IsSequence() || c.size() != 2) fleet.failAt(c, key, "must be a cell [row, col]");
    try {
      starts.push_back({c[0].as<int>(), c[1].as<int>()});
    } catch (const YAML::Exception&) {
      fleet.failAt(c, key, "must be a cell [row, col] of two integers");
    }
  }
  return starts;
}

/// fleet.bases: a count (bases spread over the map) or a list of [x, y].
void readBases(const YamlSection& fleet, MissionConfig& cfg) {
  const YAML::Node n = fleet.get("bases");
  if (!n || n.IsNull()) return;
  for (const char* other : {"base_xy", "starts"}) {
    if (fleet.has(other))
      fleet.failKey("bases", std::string("cannot be given together with 'fleet.") + other + "'");
  }
  if (n.IsScalar()) {
    fleet.read("bases", cfg.spread_bases, 1, 10000);
    return;
  }
  const std::vector<YAML::Node> items = fleet.list("bases", "[x, y] positions");
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string at = fleet.keyPath("bases[" + std::to_string(i) + "]");
    if (!items[i].IsSequence() || items[i].size() != 2)
      fleet.failAt(items[i], at, "must be [x, y] in map metres");
    cfg.bases.push_back(
        {fleet.numberAt(items[i][0], at + "[0]"), fleet.numberAt(items[i][1], at + "[1]")});
  }
}

std::optional<TurnSet> readMaxTurn(const YamlSection& section) {
  const auto deg = section.number("max_turn_deg");
  if (!deg) return std::nullopt;
  if (*deg != 45.0 && *deg != 90.0 && *deg != 135.0 && *deg != 180.0) {
    section.failKey("max_turn_deg",
                    "must be 45, 90, 135 or 180 (the largest heading change of one step), found " +
                        formatNumber(*deg));
  }
  return TurnSet(static_cast<int>(*deg / 45.0));
}

std::optional<VehicleType> readVehicle(const YamlSection& section) {
  const auto text = section.text("vehicle");
  if (!text) return std::nullopt;
  if (*text != "multirotor" && *text != "fixed-wing") {
    section.failKey("vehicle", "must be multirotor or fixed-wing, found '" + *text + "'");
  }
  return *text == "fixed-wing" ? VehicleType::FixedWing : VehicleType::Multirotor;
}

/// The flight-time keys a fleet and each of its groups may give.
void readFlightTime(const YamlSection& section, double& endurance_s, double& reserve_s,
                    double& turnaround_s) {
  section.read("endurance_h", endurance_s, kPositive, 3600.0);
  section.read("reserve_min", reserve_s, kNonNegative, 60.0);
  section.read("turnaround_min", turnaround_s, kNonNegative, 60.0);
}

void readFleet(const YamlSection& fleet, MissionConfig& cfg) {
  if (fleet.has("groups")) {
    for (const char* key : {"count", "starts"}) {
      if (fleet.has(key)) {
        fleet.failKey(key, std::string("cannot be given together with 'fleet.groups' (") +
                               (key == std::string("count") ? "each group has its count"
                                                            : "groups start from their bases") +
                               ")");
      }
    }
  }
  fleet.read("count", cfg.uav_count, 1);
  cfg.starts = readStarts(fleet);
  if (const auto base = fleet.numbers<2>("base_xy")) {
    if (!cfg.starts.empty())
      fleet.failKey("base_xy", "cannot be given together with 'fleet.starts'");
    cfg.bases = {Eigen::Vector2d((*base)[0], (*base)[1])};
  }
  readBases(fleet, cfg);
  if (const auto deg = fleet.number("start_heading_deg", {0.0, 360.0})) {
    const double steps = *deg / 45.0;
    if (std::abs(steps - std::round(steps)) > 1e-9) {
      fleet.failKey("start_heading_deg",
                    "must be a multiple of 45 (0 = north, clockwise), found " + formatNumber(*deg));
    }
    cfg.start_heading = static_cast<int>(std::lround(steps)) % kHeadingCount;
  }
  fleet.read("speed_kmh", cfg.speed_mps, kPositive, 1.0 / 3.6);
  if (const auto turns = readMaxTurn(fleet)) cfg.turns = *turns;
  cfg.vehicle = readVehicle(fleet);
  fleet.read("return_to_base", cfg.return_to_base);
  if (const auto rule = fleet.text("step_time")) {
    if (*rule != "distance" && *rule != "uniform") {
      fleet.failKey("step_time",
                    "must be distance (a diagonal step takes sqrt(2) longer) or uniform (every "
                    "step takes cell_size / speed), found '" +
                        *rule + "'");
    }
    cfg.step_time = *rule == "uniform" ? StepTime::Uniform : StepTime::Distance;
  }
  fleet.read("altitude_m", cfg.altitude_m, kPositive);
  if (const auto ref = fleet.text("altitude_reference")) {
    if (*ref != "agl" && *ref != "amsl") {
      fleet.failKey("altitude_reference",
                    "must be agl (above the ground under the UAV) or amsl "
                    "(above sea level), found '" +
                        *ref + "'");
    }
    cfg.altitude_reference = *ref == "amsl" ? AltitudeReference::Amsl : AltitudeReference::Agl;
  }
  fleet.read("terrain_margin_m", cfg.terrain_margin_m, kNonNegative);
  if (const auto v = fleet.number("terrain_following_m", kNonNegative)) {
    cfg.terrain_following_m = *v;
  }
  fleet.read("max_climb_deg", cfg.max_climb_deg, {0.0, 90.0, true});
  readFlightTime(fleet, cfg.endurance_s, cfg.reserve_s, cfg.turnaround_s);
  if (!cfg.starts.empty() && static_cast<int>(cfg.starts.size()) != cfg.uav_count) {
    fleet.failKey("starts", "lists " + std::to_string(cfg.starts.size()) +
                                " cells but 'fleet.count' is " + std::to_string(cfg.uav_count));
  }
}

void readSensor(const YamlSection& sensor, MissionConfig& cfg) {
  if (const auto r = sensor.number("radius_m", kNonNegative)) {
    cfg.sensor_radius_m = *r;
    for (const char* k : {"half_angle_deg", "tilt_deg"}) {
      if (sensor.has(k)) sensor.failKey(k, "cannot be combined with 'sensor.radius_m'");
    }
  }
  sensor.read("half_angle_deg", cfg.half_angle_deg, {0.0, 90.0});
  sensor.read("tilt_deg", cfg.tilt_deg, {-90.0, 90.0});
  if (cfg.half_angle_deg + std::abs(cfg.tilt_deg) >= 90.0) {
    sensor.failKey(sensor.has("tilt_deg") ? "tilt_deg" : "half_angle_deg",
                   "half_angle_deg + |tilt_deg| must be below 90");
  }
  sensor.read("p_d", cfg.detection.p_d, kUnit);
  sensor.read("p_fa", cfg.detection.p_fa, kUnit);
  sensor.read("occlusion", cfg.occlusion);
  sensor.finish();
}

void readMission(const YamlSection& mission, MissionConfig& cfg) {
  if (mission.has("duration_min") && mission.has("duration_steps")) {
    mission.failKey("duration_steps", "cannot be given together with 'mission.duration_min'");
  }
  if (const auto d = mission.number("duration_min", kPositive)) cfg.duration_s = *d * 60.0;
  if (const auto n = mission.integer("duration_steps", 1)) {
    cfg.duration_steps = static_cast<int>(*n);
    cfg.duration_s.reset();
  }
  mission.read("separation_m", cfg.separation_m, kNonNegative);
  mission.read("comm_range_m", cfg.comm_range_m, kPositive);
  mission.read("simulate", cfg.simulate);
  if (const auto start = mission.text("start_time")) {
    if (!geometry::parseIsoTime(*start)) {
      mission.failKey("start_time",
                      "must be an ISO 8601 date-time with a zone, e.g. 2026-12-17T08:30:00Z, "
                      "found '" +
                          *start + "'");
    }
    cfg.start_time = *start;
  }
  mission.read("targets", cfg.target_count, 0);
  mission.read("high_probability_threshold", cfg.high_probability_threshold, kUnit);
  mission.read("discount_per_km", cfg.discount_per_km, kUnit);
  if (!(cfg.discount_per_km > 0.0)) {
    mission.failKey("discount_per_km", "must lie in (0, 1]: 1 counts a find the same whenever");
  }
  mission.finish();
}

void readPattern(const YamlSection& pattern, PatternSettings& p) {
  if (const auto xy = pattern.numbers<2>("datum_xy"))
    p.datum_xy = Eigen::Vector2d((*xy)[0], (*xy)[1]);
  if (const auto ll = pattern.numbers<2>("datum_lat_lon")) {
    if (p.datum_xy) pattern.failKey("datum_lat_lon", "cannot be given together with 'datum_xy'");
    if (std::abs((*ll)[0]) > 90.0 || std::abs((*ll)[1]) > 180.0) {
      pattern.failKey("datum_lat_lon", "must be [latitude, longitude] in degrees");
    }
    p.datum_lat_lon = Eigen::Vector2d((*ll)[0], (*ll)[1]);
  }
  if (const auto s = pattern.number("spacing_m")) {
    if (!(*s > 0.0)) {
      pattern.failKey("spacing_m", "(the track spacing S) must be > 0, found " + formatNumber(*s));
    }
    p.spacing_m = *s;
  }
  if (const auto c = pattern.number("coverage_factor")) {
    if (!(*c > 0.0)) {
      pattern.failKey("coverage_factor", "(C = W / S) must be > 0, found " + formatNumber(*c));
    }
    p.coverage_factor = *c;
  }
  if (const auto o = pattern.number("orientation_deg", {-360.0, 360.0})) p.orientation_deg = *o;
  if (const auto r = pattern.number("radius_m")) {
    if (!(*r > 0.0)) {
      pattern.failKey("radius_m", "(the sector radius R) must be > 0, found " + formatNumber(*r));
    }
    p.radius_m = *r;
  }
  pattern.finish();
}

void readPlanner(const YamlSection& planner, MissionConfig& cfg) {
  PlannerSettings& p = cfg.planner;
  if (const auto kind = planner.text("kind")) {
    if (findPlanner(*kind) == nullptr) {
      planner.failKey("kind", "must be one of " + plannerNameList() + ", found '" + *kind + "'");
    }
    p.kind = *kind;
  }
  const YamlSection pso = planner.child("pso");
  pso.read("inertia", p.pso.inertia, {0.0, 2.0});
  pso.read("cognitive", p.pso.cognitive, {0.0, 4.0});
  pso.read("social", p.pso.social, {0.0, 4.0});
  pso.finish();
  const YamlSection allocation = planner.child("allocation");
  allocation.read("period_min", p.allocation.period_min, kPositive);
  allocation.read("attraction_km", p.allocation.attraction_km, kNonNegative);
  allocation.read("weight", p.allocation.weight, {0.0, 10.0});
  allocation.read("mass_weight", p.allocation.mass_weight, {0.0, 100.0});
  allocation.finish();
  planner.read("horizon", p.horizon, 1);
  planner.read("population", p.de.population, 1);
  planner.read("generations", p.de.generations, 0);
  planner.read("mutation_factor", p.de.mutation_factor, {0.0, 2.0});
  planner.read("crossover_rate", p.de.crossover_rate, kUnit);
  planner.read("reset_rate", p.de.reset_rate, kUnit);
  planner.read("steps_per_cycle", p.steps_per_cycle, 1);
  if (const auto objective = planner.text("objective")) {
    if (*objective == "auto") {
      p.objective = Objective::Auto;
    } else if (*objective == "reward") {
      p.objective = Objective::Reward;
    } else if (*objective == "pos") {
      p.objective = Objective::Pos;
    } else {
      planner.failKey("objective", "must be auto, reward or pos, found '" + *objective + "'");
    }
  }
  readPattern(planner.child("pattern"), p.pattern);
  const YamlSection weights = planner.child("weights");
  readWeights(weights, "inside", p.weights_inside);
  readWeights(weights, "outside", p.weights_outside);
  weights.finish();
  planner.finish();
}

/// targets.motion.drift: one velocity {east_mps, north_mps} or a table of them from given minutes.
void readDrift(const YamlSection& motion, MotionConfig& m) {
  const YAML::Node n = motion.get("drift");
  if (!n || n.IsNull()) return;
  const NumberRange any{-kInf, kInf, false};
  if (n.IsMap()) {
    const YamlSection d = motion.child("drift");
    DriftSegment seg;
    d.read("east_mps", seg.east_mps, any);
    d.read("north_mps", seg.north_mps, any);
    d.finish();
    m.drift.push_back(seg);
    return;
  }
  if (!n.IsSequence() || n.size() == 0) {
    motion.failKey("drift",
                   "must be {east_mps, north_mps} or a list of {from_min, east_mps, north_mps}");
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YamlSection d = motion.item("drift", i);
    DriftSegment seg;
    const auto from = d.number("from_min", kNonNegative);
    if (!from) d.fail("needs 'from_min' (the table's rows start at given minutes)");
    seg.from_s = *from * 60.0;
    d.read("east_mps", seg.east_mps, any);
    d.read("north_mps", seg.north_mps, any);
    d.finish();
    if (i == 0 && seg.from_s != 0.0) {
      d.failKey("from_min", "of the first row must be 0, found " + formatNumber(*from));
    }
    if (i > 0 && !(seg.from_s > m.drift.back().from_s)) {
      d.failKey("from_min", "must be after the row before (" +
                                formatNumber(m.drift.back().from_s / 60.0) + "), found " +
                                formatNumber(*from) + ": the table's times must increase");
    }
    m.drift.push_back(seg);
  }
}

void readTargets(const YamlSection& targets, MissionConfig& cfg) {
  MotionConfig& m = cfg.motion;
  const YAML::Node node = targets.get("motion");
  if (node && node.IsScalar()) {
    if (node.Scalar() != "static") {
      targets.failKey("motion",
                      "must be static or a mapping of drift, diffusion, roads, "
                      "step_min, found '" +
                          node.Scalar() + "'");
    }
  } else {
    const YamlSection motion = targets.child("motion");
    readDrift(motion, m);
    const YamlSection diffusion = motion.child("diffusion");
    if (diffusion.has("speed_mps") && diffusion.has("coefficient_m2_per_s")) {
      diffusion.failKey("coefficient_m2_per_s", "cannot be given together with 'speed_mps'");
    }
    if (const auto v = diffusion.number("speed_mps", kNonNegative)) m.diffusion_speed_mps = *v;
    diffusion.read("coefficient_m2_per_s", m.diffusion_m2_per_s, kNonNegative);
    diffusion.finish();
    if (motion.has("roads")) {
      if (!m.drift.empty()) motion.failKey("roads", "cannot be combined with 'drift'");
      const YamlSection roads = motion.child("roads");
      RoadMotion r;
      roads.read("speed_mps", r.speed_mps, kNonNegative);
      roads.read("leave_per_km", r.leave_per_km, kUnit);
      roads.read("min_buffer", r.min_buffer, {0.0, 1.0, true});
      roads.finish();
      m.roads = r;
    }
    if (const auto step = motion.number("step_min", kPositive)) m.step_s = *step * 60.0;
    motion.finish();
  }
  if (targets.has("last_known")) {
    const YamlSection lk = targets.child("last_known");
    LastKnownPosition p;
    if (const auto xy = lk.numbers<2>("xy")) p.xy = Eigen::Vector2d((*xy)[0], (*xy)[1]);
    if (const auto ll = lk.numbers<2>("lat_lon")) {
      if (p.xy) lk.failKey("lat_lon", "cannot be given together with 'xy'");
      if (std::abs((*ll)[0]) > 90.0 || std::abs((*ll)[1]) > 180.0) {
        lk.failKey("lat_lon", "must be [latitude, longitude] in degrees");
      }
      p.lat_lon = Eigen::Vector2d((*ll)[0], (*ll)[1]);
    }
    if (!p.xy && !p.lat_lon) lk.fail("needs 'xy' (map metres) or 'lat_lon' (degrees)");
    lk.read("minutes_before_start", p.before_start_s, kNonNegative, 60.0);
    lk.finish();
    cfg.last_known = p;
  }
  targets.finish();
}

void readFaults(const YamlSection& faults, MissionConfig& cfg) {
  if (const auto mode = faults.text("mode")) {
    if (*mode == "none") {
      cfg.fault_mode = FaultMode::None;
    } else if (*mode == "scheduled") {
      cfg.fault_mode = FaultMode::Scheduled;
    } else if (*mode == "random") {
      cfg.fault_mode = FaultMode::Random;
    } else {
      faults.failKey("mode", "must be one of none, scheduled, random, found '" + *mode + "'");
    }
  }
  const YAML::Node list = faults.get("scheduled");
  if (list && !list.IsNull()) {
    if (!list.IsSequence()) faults.failKey("scheduled", "must be a list of {uav, minute}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YamlSection item = faults.item("scheduled", i);
      const auto uav = item.integer("uav", 1);
      const auto minute = item.number("minute", kNonNegative);
      item.finish();
      if (!uav || !minute) item.fail("needs both 'uav' and 'minute'");
      if (*uav > cfg.uav_count) {
        item.failKey("uav", "names UAV " + std::to_string(*uav) + " but the fleet has " +
                                std::to_string(cfg.uav_count) + " (ids are 1-based)");
      }
      cfg.scheduled_faults.push_back({static_cast<int>(*uav), *minute * 60.0});
    }
    if (!faults.has("mode")) cfg.fault_mode = FaultMode::Scheduled;
  }
  faults.read("rate_per_hour", cfg.fault_rate_per_hour, kNonNegative);
  if (cfg.fault_mode != FaultMode::Scheduled && !cfg.scheduled_faults.empty()) {
    faults.failKey("scheduled", "is given but 'faults.mode' is not scheduled");
  }
  faults.finish();
}

/// fleet.groups, after fleet: and sensor: (their values are each group's defaults).
void readGroups(const YamlSection& fleet, MissionConfig& cfg) {
  if (!fleet.has("groups")) return;
  const std::vector<YAML::Node> items = fleet.list("groups", "vehicle groups");
  cfg.uav_count = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const YamlSection g = fleet.item("groups", i);
    VehicleGroup group;
    group.name = g.text("name").value_or("group " + std::to_string(i + 1));
    if (!g.has("count")) g.fail("needs a 'count' (its number of UAVs, >= 1)");
    g.read("count", group.count, 1, 100000);
    group.vehicle = readVehicle(g).value_or(cfg.vehicle.value_or(VehicleType::Multirotor));
    group.speed_mps = cfg.speed_mps;
    g.read("speed_kmh", group.speed_mps, kPositive, 1.0 / 3.6);
    group.altitude_m = cfg.altitude_m;
    g.read("altitude_m", group.altitude_m, kPositive);
    group.turns = readMaxTurn(g).value_or(cfg.turns);
    group.endurance_s = cfg.endurance_s;
    group.reserve_s = cfg.reserve_s;
    group.turnaround_s = cfg.turnaround_s;
    readFlightTime(g, group.endurance_s, group.reserve_s, group.turnaround_s);
    group.sensor_radius_m = cfg.sensor_radius_m;
    group.half_angle_deg = cfg.half_angle_deg;
    group.tilt_deg = cfg.tilt_deg;
    if (g.has("sensor")) {
      const YamlSection sensor = g.child("sensor");
      for (const char* shared : {"p_d", "p_fa", "occlusion"}) {
        if (sensor.has(shared)) {
          sensor.failKey(shared,
                         "is the whole fleet's: give it under 'sensor:' (groups differ "
                         "in their footprint: radius_m or half_angle_deg and tilt_deg)");
        }
      }
      if (const auto r = sensor.number("radius_m", kNonNegative)) {
        group.sensor_radius_m = *r;
        for (const char* k : {"half_angle_deg", "tilt_deg"}) {
          if (sensor.has(k)) sensor.failKey(k, "cannot be combined with 'radius_m'");
        }
      } else if (sensor.has("half_angle_deg") || sensor.has("tilt_deg")) {
        group.sensor_radius_m.reset();
      }
      sensor.read("half_angle_deg", group.half_angle_deg, {0.0, 90.0});
      sensor.read("tilt_deg", group.tilt_deg, {-90.0, 90.0});
      sensor.finish();
    }
    if (const auto base = g.numbers<2>("base_xy")) {
      group.bases = {Eigen::Vector2d((*base)[0], (*base)[1])};
    }
    if (const auto kind = g.text("planner")) {
      if (findPlanner(*kind) == nullptr) {
        g.failKey("planner", "must be one of " + plannerNameList() + ", found '" + *kind + "'");
      }
      if (findPlanner(*kind)->portfolio) {
        g.failKey("planner", "'" + *kind +
                                 "' chooses a planner for the whole fleet; give a group one "
                                 "planner (planner.kind: auto plans the groups without one)");
      }
      group.planner = *kind;
    }
    g.finish();
    cfg.uav_count += group.count;
    cfg.groups.push_back(std::move(group));
  }
}

MissionConfig parseSections(const YamlSection& top) {
  MissionConfig cfg;
  if (const auto seed = top.unsignedInteger("seed")) cfg.seed = *seed;
  const YamlSection fleet = top.child("fleet");
  readFleet(fleet, cfg);
  readSensor(top.child("sensor"), cfg);
  readGroups(fleet, cfg);
  fleet.finish();
  readMission(top.child("mission"), cfg);
  readTargets(top.child("targets"), cfg);
  readPlanner(top.child("planner"), cfg);
  readFaults(top.child("faults"), cfg);
  const YamlSection limits = top.child("limits");
  limits.read("max_memory_gb", cfg.limits.max_memory_gb, kPositive);
  limits.finish();
  top.finish();
  cfg.source = top.source();
  return cfg;
}

/// yaml-cpp throws from lookups in unusual documents (e.g. a mapping used as a key); those are
/// still the user's file to fix.
template <typename Read>
MissionConfig withYamlErrors(const std::string& source, Read&& read) {
  try {
    return parseSections(read());
  } catch (const YAML::Exception& e) {
    throw InputError(
        source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1),
        "unexpected YAML structure (" + e.msg + ")");
  }
}

}  // namespace

MissionConfig parseMissionConfig(const std::string& yaml_text, const std::string& source) {
  return withYamlErrors(source, [&] { return YamlSection::parse(yaml_text, source); });
}

MissionConfig loadMissionConfig(const std::filesystem::path& yaml) {
  return withYamlErrors(yaml.string(), [&] { return YamlSection::load(yaml); });
}

void validateConfig(const MissionConfig& c, const std::string& source) {
  auto bad = [&](const std::string& key, const std::string& problem) {
    throw InputError(source, "key '" + key + "' " + problem);
  };
  if (c.uav_count < 1) {
    bad("fleet.count", "must be >= 1, found " + std::to_string(c.uav_count));
  }
  if (!(c.speed_mps > 0.0)) {
    bad("fleet.speed_kmh", "must be > 0");
  }
  if (!(c.altitude_m > 0.0)) {
    bad("fleet.altitude_m", "must be > 0");
  }
  if (!(c.endurance_s > 0.0)) {
    bad("fleet.endurance_h", "must be > 0");
  }
  if (c.start_heading < 0 || c.start_heading >= kHeadingCount) {
    bad("fleet.start_heading_deg", "must be a multiple of 45 in [0, 360)");
  }
  if (c.sensor_radius_m && !(*c.sensor_radius_m >= 0.0)) {
    bad("sensor.radius_m", "must be >= 0");
  }
  for (auto [key, v] : {std::pair<const char*, double>{"sensor.p_d", c.detection.p_d},
                        {"sensor.p_fa", c.detection.p_fa},
                        {"mission.high_probability_threshold", c.high_probability_threshold},
                        {"planner.crossover_rate", c.planner.de.crossover_rate},
                        {"planner.reset_rate", c.planner.de.reset_rate}}) {
    if (!(v >= 0.0 && v <= 1.0)) {
      bad(key, "must lie in [0, 1], found " + formatNumber(v));
    }
  }
  if (!(c.detection.p_d > c.detection.p_fa)) {
    bad("sensor.p_d", "(" + formatNumber(c.detection.p_d) +
                          ") must be greater than 'sensor.p_fa' (" +
                          formatNumber(c.detection.p_fa) +
                          "): a sensor that reports a target "
                          "no more often where one is than where none is tells nothing");
  }
  if (c.duration_s.has_value() == c.duration_steps.has_value()) {
    bad("mission.duration_min",
        "exactly one of 'mission.duration_min' and "
        "'mission.duration_steps' must be given");
  }
  if (c.duration_s && !(*c.duration_s > 0.0)) {
    bad("mission.duration_min", "must be > 0, found " + formatNumber(*c.duration_s / 60.0));
  }
  if (c.duration_steps && *c.duration_steps < 1) {
    bad("mission.duration_steps", "must be >= 1");
  }
  for (int g = 0; g < groupCount(c); ++g) {
    const MissionConfig v = groupConfig(c, g);
    const std::string fleet =
        c.groups.empty() ? "fleet." : "fleet.groups[" + std::to_string(g) + "].";
    if (!(v.reserve_s < v.endurance_s)) {
      bad(fleet + "reserve_min",
          "(" + formatNumber(v.reserve_s / 60.0) + " min) must be smaller than the endurance '" +
              fleet + "endurance_h' (" + formatNumber(v.endurance_s / 3600.0) + " h)");
    }
    if (!(v.turnaround_s >= 0.0)) bad(fleet + "turnaround_min", "must be >= 0");
    if (!v.sensor_radius_m &&
        !(v.half_angle_deg + std::abs(v.tilt_deg) < 90.0 && v.half_angle_deg >= 0.0)) {
      bad(c.groups.empty() ? "sensor.half_angle_deg" : fleet + "sensor.half_angle_deg",
          "with |tilt_deg| must lie in [0, 90)");
    }
    // Returning UAVs fly sorties for as long as the mission lasts; others fly it in one go.
    if (!c.return_to_base && c.duration_s && *c.duration_s > v.endurance_s) {
      bad("mission.duration_min", "(" + formatNumber(*c.duration_s / 60.0) +
                                      " min) exceeds the endurance '" + fleet + "endurance_h' (" +
                                      formatNumber(v.endurance_s / 3600.0) +
                                      " h); with 'fleet.return_to_base: true' the UAVs fly "
                                      "several sorties instead");
    }
  }
  if (!(c.separation_m >= 0.0)) {
    bad("mission.separation_m", "must be >= 0");
  }
  if (!(c.separation_m < c.comm_range_m)) {
    bad("mission.separation_m", "(d_1 = " + formatNumber(c.separation_m) +
                                    " m) must be smaller than 'mission.comm_range_m' (d_2 = " +
                                    formatNumber(c.comm_range_m) + " m)");
  }
  if (c.target_count < 0) {
    bad("mission.targets", "must be >= 0");
  }
  if (c.planner.horizon < 1) {
    bad("planner.horizon", "(L) must be >= 1, found " + std::to_string(c.planner.horizon));
  }
  if (c.planner.horizon > 64) {
    bad("planner.horizon", "(L) must be <= 64, found " + std::to_string(c.planner.horizon));
  }
  if (c.planner.de.population < 1) {
    bad("planner.population", "must be >= 1, found " + std::to_string(c.planner.de.population));
  }
  if (c.planner.de.generations < 0) {
    bad("planner.generations", "must be >= 0");
  }
  if (!(c.limits.max_memory_gb > 0.0 && std::isfinite(c.limits.max_memory_gb))) {
    bad("limits.max_memory_gb",
        "must be a number > 0, found " + formatNumber(c.limits.max_memory_gb));
  }
  if (const double bytes = optimizerMemoryBytes(c); bytes > c.limits.max_memory_gb * 1e9) {
    bad("planner.population",
        "x 'planner.horizon' (" + std::to_string(c.planner.de.population) + " x " +
            std::to_string(c.planner.horizon) + " genes) needs an estimated " +
            formatNumber(bytes / 1e9) + " GB for the optimizer, over the memory budget of " +
            formatNumber(c.limits.max_memory_gb) + " GB (limits.max_memory_gb)");
  }
  const PatternSettings& pattern = c.planner.pattern;
  if (pattern.spacing_m && !(*pattern.spacing_m > 0.0)) {
    bad("planner.pattern.spacing_m",
        "(the track spacing S) must be > 0, found " + formatNumber(*pattern.spacing_m));
  }
  if (!(pattern.coverage_factor > 0.0 && std::isfinite(pattern.coverage_factor))) {
    bad("planner.pattern.coverage_factor",
        "(C = W / S) must be > 0, found " + formatNumber(pattern.coverage_factor));
  }
  if (pattern.radius_m && !(*pattern.radius_m > 0.0)) {
    bad("planner.pattern.radius_m",
        "(the sector radius R) must be > 0, found " + formatNumber(*pattern.radius_m));
  }
  if (pattern.datum_xy && pattern.datum_lat_lon) {
    bad("planner.pattern.datum_lat_lon", "cannot be given together with 'datum_xy'");
  }
  if (!(c.planner.de.mutation_factor >= 0.0 && c.planner.de.mutation_factor <= 2.0)) {
    bad("planner.mutation_factor", "must lie in [0, 2]");
  }
  if (c.planner.steps_per_cycle < 1 || c.planner.steps_per_cycle > c.planner.horizon) {
    bad("planner.steps_per_cycle",
        "must lie in [1, planner.horizon = " + std::to_string(c.planner.horizon) + "], found " +
            std::to_string(c.planner.steps_per_cycle));
  }
  for (auto [key, w] :
       {std::pair<const char*, RewardWeights>{"planner.weights.inside", c.planner.weights_inside},
        {"planner.weights.outside", c.planner.weights_outside}}) {
    if (!(w.beta2 >= 0 && w.beta3 >= 0 && w.beta4 >= 0 && w.beta2 + w.beta3 + w.beta4 > 0)) {
      bad(key, "must be non-negative and not all 0");
    }
  }
  if (!c.starts.empty() && static_cast<int>(c.starts.size()) != c.uav_count) {
    bad("fleet.starts", "must list exactly 'fleet.count' cells");
  }
  for (std::size_t i = 0; i < c.scheduled_faults.size(); ++i) {
    const auto& f = c.scheduled_faults[i];
    const std::string key = "faults.scheduled[" + std::to_string(i) + "]";
    if (f.uav < 1 || f.uav > c.uav_count) {
      bad(key + ".uav",
          "must name a UAV 1.." + std::to_string(c.uav_count) + ", found " + std::to_string(f.uav));
    }
    if (!(f.time_s >= 0.0)) {
      bad(key + ".minute", "must be >= 0");
    }
  }
  if (c.fault_mode == FaultMode::Random && !(c.fault_rate_per_hour > 0.0)) {
    bad("faults.rate_per_hour", "must be > 0 when 'faults.mode' is random");
  }
}

int groupOfUav(const MissionConfig& config, int index) {
  int first = 0;
  for (std::size_t g = 0; g < config.groups.size(); ++g) {
    first += config.groups[g].count;
    if (index < first) return static_cast<int>(g);
  }
  return 0;
}

MissionConfig groupConfig(const MissionConfig& config, int group) {
  if (config.groups.empty()) return config;
  MissionConfig c = config;
  const VehicleGroup& g = config.groups[static_cast<std::size_t>(group)];
  c.vehicle = g.vehicle;
  c.speed_mps = g.speed_mps;
  c.altitude_m = g.altitude_m;
  c.turns = g.turns;
  c.endurance_s = g.endurance_s;
  c.reserve_s = g.reserve_s;
  c.turnaround_s = g.turnaround_s;
  c.sensor_radius_m = g.sensor_radius_m;
  c.half_angle_deg = g.half_angle_deg;
  c.tilt_deg = g.tilt_deg;
  if (!g.bases.empty()) {
    c.bases = g.bases;
    c.spread_bases = 0;
  }
  if (g.planner) c.planner.kind = *g.planner;
  return c;
}

FootprintShape footprintShape(const MissionConfig& config) {
  if (config.sensor_radius_m) {
    return {*config.sensor_radius_m, *config.sensor_radius_m};
  }
  return footprintFromOptics(config.altitude_m, config.half_angle_deg, config.tilt_deg);
}

std::optional<EnterableGround> enterableGround(const PlanningMap& map) {
  const geometry::Raster<float>& z = map.elevation;
  if (z.mat().empty() || z.rows() != map.prior.rows() || z.cols() != map.prior.cols()) {
    return std::nullopt;
  }
  EnterableGround g;
  double sum = 0.0;
  for (int r = 0; r < z.rows(); ++r) {
    for (int c = 0; c < z.cols(); ++c) {
      const double h = z(r, c);
      if (map.obstacle(r, c) != 0 || std::isnan(h)) {
        continue;
      }
      if (g.cells == 0 || h > g.highest_m) {
        g.highest_m = h;
        g.highest_cell = {r, c};
      }
      sum += h;
      ++g.cells;
    }
  }
  if (g.cells == 0) {
    return std::nullopt;
  }
  g.mean_m = sum / g.cells;
  return g;
}

FootprintShape footprintShape(const MissionConfig& config, const PlanningMap& map) {
  if (config.sensor_radius_m || config.altitude_reference != AltitudeReference::Amsl) {
    return footprintShape(config);
  }
  const std::optional<EnterableGround> ground = enterableGround(map);
  if (!ground) {
    return footprintShape(config);
  }
  // Below the mean ground only when setUpMission was skipped; the cell below then.
  const double h = std::max(0.0, config.altitude_m - ground->mean_m);
  FootprintShape shape = footprintFromOptics(h, config.half_angle_deg, config.tilt_deg);
  shape.height_is_mean_above_ground = true;
  return shape;
}

double terrainFollowingM(const MissionConfig& config) {
  if (config.altitude_reference == AltitudeReference::Amsl) return 0.0;
  return config.terrain_following_m.value_or(config.altitude_m / 5.0);
}

double missionDurationS(const MissionConfig& config, const geometry::GridSpec& spec) {
  if (config.duration_steps) {
    return *config.duration_steps * straightStepS(config, spec);
  }
  return config.duration_s.value_or(0.0);
}

}  // namespace deroa::planner
