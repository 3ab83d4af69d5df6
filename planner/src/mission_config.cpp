// SPDX-License-Identifier: MIT
#include "deroa/planner/mission_config.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/geometry/yaml_checks.hpp"
#include "deroa/planner/memory_budget.hpp"
#include "deroa/planner/mission_result.hpp"
#include "deroa/planner/planner_registry.hpp"

namespace deroa::planner {

namespace {

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// Walks one YAML mapping, remembering which keys were read; finish() rejects the others.
class Section {
 public:
  Section(const YAML::Node& node, std::string path, const std::string& source)
      : node_(node), path_(std::move(path)), source_(source) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) {
      fail(node_, "must be a mapping of keys");
    }
  }

  std::string keyPath(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& problem) const {
    throw InputError(
        where(at), "key '" + (path_.empty() ? std::string("(top level)") : path_) + "' " + problem);
  }
  [[noreturn]] void failKey(const YAML::Node& at,
                            const std::string& key,
                            const std::string& problem) const {
    throw InputError(where(at), "key '" + keyPath(key) + "' " + problem);
  }

  std::string where(const YAML::Node& at) const {
    const YAML::Mark m = at.Mark();
    if (m.line < 0) {
      return source_;
    }
    return source_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  }

  YAML::Node get(const std::string& key) {
    known_.insert(key);
    if (!node_ || !node_.IsMap()) {
      return YAML::Node();
    }
    return node_[key];
  }

  bool has(const std::string& key) {
    const YAML::Node n = get(key);
    return n && !n.IsNull();
  }

  template <typename T>
  std::optional<T> scalar(const std::string& key, const std::string& type_name) {
    const YAML::Node n = get(key);
    if (!n || n.IsNull()) {
      return std::nullopt;
    }
    if (!n.IsScalar()) {
      failKey(n, key, "must be " + type_name);
    }
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      failKey(n, key, "must be " + type_name + ", found '" + n.Scalar() + "'");
    }
  }

  void readInt(const std::string& key, int& out, int min_value) {
    if (auto v = scalar<long long>(key, "an integer")) {
      if (*v < min_value || *v > 1000000000LL) {
        failKey(
            get(key), key,
            "must be an integer >= " + std::to_string(min_value) + ", found " + std::to_string(*v));
      }
      out = static_cast<int>(*v);
    }
  }

  /// Reads a number, converting it by `scale`; checks lo ≤ v (or lo < v) and v ≤ hi in file units.
  void readNumber(
      const std::string& key, double& out, double lo, double hi, bool lo_open, double scale = 1.0) {
    if (auto v = scalar<double>(key, "a number")) {
      const bool ok = std::isfinite(*v) && (lo_open ? *v > lo : *v >= lo) && *v <= hi;
      if (!ok) {
        std::string range = std::string(lo_open ? "> " : ">= ") + formatNumber(lo);
        if (std::isfinite(hi)) {
          range += " and <= " + formatNumber(hi);
        }
        failKey(get(key), key, "must be a number " + range + ", found " + formatNumber(*v));
      }
      out = *v * scale;
    }
  }

  void finish() const {
    if (!node_ || !node_.IsMap()) {
      return;
    }
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      if (known_.count(key) == 0) {
        std::string expected;
        for (const auto& k : known_) {
          expected += (expected.empty() ? "" : ", ") + k;
        }
        throw InputError(where(it->first), "key '" + keyPath(key) +
                                               "' is unknown (expected one of: " + expected + ")");
      }
    }
  }

  Section child(const std::string& key) { return Section(get(key), keyPath(key), source_); }
  const std::string& source() const { return source_; }

 private:
  YAML::Node node_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> known_;
};


constexpr double kInf = std::numeric_limits<double>::infinity();

void readWeights(Section& parent, const std::string& key, RewardWeights& w) {
  Section s = parent.child(key);
  s.readNumber("communication", w.beta2, 0.0, 1.0, false);
  s.readNumber("energy", w.beta3, 0.0, 1.0, false);
  s.readNumber("coverage", w.beta4, 0.0, 1.0, false);
  s.finish();
}

std::optional<Eigen::Vector2d> readPair(Section& s, const std::string& key, const char* what) {
  const YAML::Node n = s.get(key);
  if (!n || n.IsNull()) {
    return std::nullopt;
  }
  if (!n.IsSequence() || n.size() != 2) {
    s.failKey(n, key, std::string("must be a pair ") + what);
  }
  try {
    return Eigen::Vector2d(n[0].as<double>(), n[1].as<double>());
  } catch (const YAML::Exception&) {
    s.failKey(n, key, std::string("must be a pair of numbers ") + what);
  }
}

MissionConfig parseNode(const YAML::Node& root, const std::string& source) {
  MissionConfig cfg;
  Section top(root, "", source);

  if (auto seed = top.scalar<unsigned long long>("seed", "a non-negative integer")) {
    cfg.seed = *seed;
  }

  {
    Section fleet = top.child("fleet");
    fleet.readInt("count", cfg.uav_count, 1);
    const YAML::Node starts = fleet.get("starts");
    if (starts && !starts.IsNull()) {
      if (!starts.IsSequence()) {
        fleet.failKey(starts, "starts", "must be a list of [row, col] cells");
      }
      for (std::size_t i = 0; i < starts.size(); ++i) {
        const YAML::Node c = starts[i];
        const std::string key = "starts[" + std::to_string(i) + "]";
        if (!c.IsSequence() || c.size() != 2) {
          fleet.failKey(c, key, "must be a cell [row, col]");
        }
        try {
          cfg.starts.push_back({c[0].as<int>(), c[1].as<int>()});
        } catch (const YAML::Exception&) {
          fleet.failKey(c, key, "must be a cell [row, col] of two integers");
        }
      }
    }
    cfg.base_xy = readPair(fleet, "base_xy", "[x, y] in map metres");
    if (!cfg.starts.empty() && cfg.base_xy) {
      fleet.failKey(fleet.get("base_xy"), "base_xy",
                    "cannot be given together with 'fleet.starts'");
    }
    if (fleet.has("start_heading_deg")) {
      double deg = 0.0;
      fleet.readNumber("start_heading_deg", deg, 0.0, 360.0, false);
      const double steps = deg / 45.0;
      if (std::abs(steps - std::round(steps)) > 1e-9) {
        fleet.failKey(
            fleet.get("start_heading_deg"), "start_heading_deg",
            "must be a multiple of 45 (0 = north, clockwise), found " + formatNumber(deg));
      }
      cfg.start_heading = static_cast<int>(std::lround(steps)) % kHeadingCount;
    }
    fleet.readNumber("speed_kmh", cfg.speed_mps, 0.0, kInf, true, 1.0 / 3.6);
    fleet.readNumber("altitude_m", cfg.altitude_m, 0.0, kInf, true);
    if (auto ref = fleet.scalar<std::string>("altitude_reference", "agl or amsl")) {
      if (*ref != "agl" && *ref != "amsl") {
        fleet.failKey(fleet.get("altitude_reference"), "altitude_reference",
                      "must be agl (above the ground under the UAV) or amsl (above sea level), "
                      "found '" + *ref + "'");
      }
      cfg.altitude_reference = *ref == "amsl" ? AltitudeReference::Amsl : AltitudeReference::Agl;
    }
    fleet.readNumber("terrain_margin_m", cfg.terrain_margin_m, 0.0, kInf, false);
    if (fleet.has("terrain_following_m")) {
      double v = 0.0;
      fleet.readNumber("terrain_following_m", v, 0.0, kInf, false);
      cfg.terrain_following_m = v;
    }
    fleet.readNumber("max_climb_deg", cfg.max_climb_deg, 0.0, 90.0, true);
    fleet.readNumber("endurance_h", cfg.endurance_s, 0.0, kInf, true, 3600.0);
    fleet.finish();
    if (!cfg.starts.empty() && static_cast<int>(cfg.starts.size()) != cfg.uav_count) {
      fleet.failKey(starts, "starts",
                    "lists " + std::to_string(cfg.starts.size()) + " cells but 'fleet.count' is " +
                        std::to_string(cfg.uav_count));
    }
  }

  {
    Section sensor = top.child("sensor");
    if (sensor.has("radius_m")) {
      double r = 0.0;
      sensor.readNumber("radius_m", r, 0.0, kInf, false);
      cfg.sensor_radius_m = r;
      for (const char* k : {"half_angle_deg", "tilt_deg"}) {
        if (sensor.has(k)) {
          sensor.failKey(sensor.get(k), k, "cannot be combined with 'sensor.radius_m'");
        }
      }
    }
    sensor.readNumber("half_angle_deg", cfg.half_angle_deg, 0.0, 90.0, false);
    sensor.readNumber("tilt_deg", cfg.tilt_deg, -90.0, 90.0, false);
    if (cfg.half_angle_deg + std::abs(cfg.tilt_deg) >= 90.0) {
      const std::string k = sensor.has("tilt_deg") ? "tilt_deg" : "half_angle_deg";
      sensor.failKey(sensor.get(k), k, "half_angle_deg + |tilt_deg| must be below 90");
    }
    sensor.readNumber("p_d", cfg.detection.p_d, 0.0, 1.0, false);
    sensor.readNumber("p_fa", cfg.detection.p_fa, 0.0, 1.0, false);
    if (auto occlusion = sensor.scalar<bool>("occlusion", "true or false")) {
      cfg.occlusion = *occlusion;
    }
    sensor.finish();
  }

  {
    Section mission = top.child("mission");
    if (mission.has("duration_min") && mission.has("duration_steps")) {
      mission.failKey(mission.get("duration_steps"), "duration_steps",
                      "cannot be given together with 'mission.duration_min'");
    }
    if (mission.has("duration_min")) {
      double d = 0.0;
      mission.readNumber("duration_min", d, 0.0, kInf, true, 60.0);
      cfg.duration_s = d;
    }
    if (mission.has("duration_steps")) {
      int n = 0;
      mission.readInt("duration_steps", n, 1);
      cfg.duration_steps = n;
      cfg.duration_s.reset();
    }
    mission.readNumber("separation_m", cfg.separation_m, 0.0, kInf, false);
    mission.readNumber("comm_range_m", cfg.comm_range_m, 0.0, kInf, true);
    mission.readInt("targets", cfg.target_count, 0);
    mission.readNumber("high_probability_threshold", cfg.high_probability_threshold, 0.0, 1.0,
                       false);
    mission.finish();
  }

  {
    Section planner = top.child("planner");
    if (auto kind = planner.scalar<std::string>("kind", "one of " + plannerNameList())) {
      if (findPlanner(*kind) == nullptr) {
        planner.failKey(planner.get("kind"), "kind",
                        "must be one of " + plannerNameList() + ", found '" + *kind + "'");
      }
      cfg.planner.kind = *kind;
    }
    {
      Section pso = planner.child("pso");
      pso.readNumber("inertia", cfg.planner.pso.inertia, 0.0, 2.0, false);
      pso.readNumber("cognitive", cfg.planner.pso.cognitive, 0.0, 4.0, false);
      pso.readNumber("social", cfg.planner.pso.social, 0.0, 4.0, false);
      pso.finish();
    }
    planner.readInt("horizon", cfg.planner.horizon, 1);
    planner.readInt("population", cfg.planner.de.population, 1);
    planner.readInt("generations", cfg.planner.de.generations, 0);
    planner.readNumber("mutation_factor", cfg.planner.de.mutation_factor, 0.0, 2.0, false);
    planner.readNumber("crossover_rate", cfg.planner.de.crossover_rate, 0.0, 1.0, false);
    planner.readNumber("reset_rate", cfg.planner.de.reset_rate, 0.0, 1.0, false);
    planner.readInt("steps_per_cycle", cfg.planner.steps_per_cycle, 1);
    Section weights = planner.child("weights");
    readWeights(weights, "inside", cfg.planner.weights_inside);
    readWeights(weights, "outside", cfg.planner.weights_outside);
    weights.finish();
    planner.finish();
  }

  {
    Section faults = top.child("faults");
    if (auto mode = faults.scalar<std::string>("mode", "one of none, scheduled, random")) {
      if (*mode == "none") {
        cfg.fault_mode = FaultMode::None;
      } else if (*mode == "scheduled") {
        cfg.fault_mode = FaultMode::Scheduled;
      } else if (*mode == "random") {
        cfg.fault_mode = FaultMode::Random;
      } else {
        faults.failKey(faults.get("mode"), "mode",
                       "must be one of none, scheduled, random, found '" + *mode + "'");
      }
    }
    const YAML::Node list = faults.get("scheduled");
    if (list && !list.IsNull()) {
      if (!list.IsSequence()) {
        faults.failKey(list, "scheduled", "must be a list of {uav, minute}");
      }
      for (std::size_t i = 0; i < list.size(); ++i) {
        Section item(list[i], faults.keyPath("scheduled[" + std::to_string(i) + "]"),
                     faults.source());
        ScheduledFault f;
        f.uav = 0;
        item.readInt("uav", f.uav, 1);
        double minute = -1.0;
        item.readNumber("minute", minute, 0.0, kInf, false);
        item.finish();
        if (f.uav == 0 || minute < 0.0) {
          item.fail(list[i], "needs both 'uav' and 'minute'");
        }
        if (f.uav > cfg.uav_count) {
          item.failKey(list[i]["uav"], "uav",
                       "names UAV " + std::to_string(f.uav) + " but the fleet has " +
                           std::to_string(cfg.uav_count) + " (ids are 1-based)");
        }
        f.time_s = minute * 60.0;
        cfg.scheduled_faults.push_back(f);
      }
      if (!faults.has("mode")) {
        cfg.fault_mode = FaultMode::Scheduled;
      }
    }
    faults.readNumber("rate_per_hour", cfg.fault_rate_per_hour, 0.0, kInf, false);
    if (cfg.fault_mode != FaultMode::Scheduled && !cfg.scheduled_faults.empty()) {
      faults.failKey(list, "scheduled", "is given but 'faults.mode' is not scheduled");
    }
    faults.finish();
  }

  {
    Section limits = top.child("limits");
    limits.readNumber("max_memory_gb", cfg.limits.max_memory_gb, 0.0, kInf, true);
    limits.finish();
  }

  top.finish();
  cfg.source = source;
  return cfg;
}

}  // namespace

MissionConfig parseMissionConfig(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = geometry::parseYaml(yaml_text, source);
  if (!root.IsMap()) {
    throw InputError(source, "mission file must be a YAML mapping of sections");
  }
  // yaml-cpp throws from lookups in unusual documents (e.g. a mapping used as a key); those
  // are still the user's file to fix.
  try {
    geometry::rejectDuplicateYamlKeys(root, source);
    return parseNode(root, source);
  } catch (const YAML::Exception& e) {
    throw InputError(
        source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1),
        "unexpected YAML structure (" + e.msg + ")");
  }
}

MissionConfig loadMissionConfig(const std::filesystem::path& yaml) {
  return parseMissionConfig(geometry::readInputFile(yaml, "a YAML file"), yaml.string());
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
  if (!c.sensor_radius_m &&
      !(c.half_angle_deg + std::abs(c.tilt_deg) < 90.0 && c.half_angle_deg >= 0.0)) {
    bad("sensor.half_angle_deg", "with |tilt_deg| must lie in [0, 90)");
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
    bad("sensor.p_d", "(" + formatNumber(c.detection.p_d) + ") must be greater than 'sensor.p_fa' (" +
                          formatNumber(c.detection.p_fa) + "): a sensor that reports a target "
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
  if (c.duration_s && *c.duration_s > c.endurance_s) {
    bad("mission.duration_min", "(" + formatNumber(*c.duration_s / 60.0) +
                                    " min) exceeds the endurance 'fleet.endurance_h' (" +
                                    formatNumber(c.endurance_s / 3600.0) + " h)");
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
            std::to_string(c.planner.horizon) + " genes) needs an estimated " + formatNumber(bytes / 1e9) +
            " GB for the optimizer, over the memory budget of " +
            formatNumber(c.limits.max_memory_gb) + " GB (limits.max_memory_gb)");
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
