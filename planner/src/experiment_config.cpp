// SPDX-License-Identifier: MIT
#include <cmath>
#include <iomanip>
#include <sstream>
#include <set>

#include <yaml-cpp/yaml.h>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/yaml_checks.hpp"
#include "deroa/planner/experiment.hpp"
#include "deroa/planner/planner_registry.hpp"

namespace deroa::planner {

const char* experimentKindName(ExperimentKind kind) {
  switch (kind) {
    case ExperimentKind::Feasibility:
      return "feasibility";
    case ExperimentKind::Robustness:
      return "robustness";
    case ExperimentKind::Quality:
      return "quality";
    case ExperimentKind::Runtime:
      return "runtime";
  }
  return "robustness";
}

std::optional<ExperimentKind> parseExperimentKind(const std::string& name) {
  for (const ExperimentKind k : {ExperimentKind::Feasibility, ExperimentKind::Robustness,
                                 ExperimentKind::Quality, ExperimentKind::Runtime}) {
    if (name == experimentKindName(k)) {
      return k;
    }
  }
  return std::nullopt;
}

namespace {

[[noreturn]] void fail(const std::string& source, const YAML::Node& n, const std::string& msg) {
  std::string where = source;
  if (n && n.Mark().line >= 0) {
    where += ":" + std::to_string(n.Mark().line + 1) + ":" + std::to_string(n.Mark().column + 1);
  }
  throw InputError(where, msg);
}

void checkKeys(const YAML::Node& n,
               const std::set<std::string>& known,
               const std::string& path,
               const std::string& source) {
  if (!n) {
    return;
  }
  if (!n.IsMap()) {
    fail(source, n, "key '" + path + "' must be a mapping");
  }
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    if (known.count(k) == 0) {
      std::string expected;
      for (const auto& s : known) {
        expected += (expected.empty() ? "" : ", ") + s;
      }
      fail(source, it->first,
           "key '" + (path.empty() ? k : path + "." + k) + "' is unknown (expected one of: " +
               expected + ")");
    }
  }
}

template <typename T>
T scalarAs(const YAML::Node& n, const std::string& key, const std::string& source, const char* what) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(source, n, "key '" + key + "' must be " + what);
  }
}

template <typename T>
std::vector<T> listAs(const YAML::Node& n,
                      const std::string& key,
                      const std::string& source,
                      const char* what) {
  if (!n.IsSequence() || n.size() == 0) {
    fail(source, n, "key '" + key + "' must be a non-empty list of " + what);
  }
  std::vector<T> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(scalarAs<T>(n[i], key + "[" + std::to_string(i) + "]", source, what));
  }
  return out;
}

/// A repeated entry would put the same seeds twice into one table cell (or one column twice):
/// refused, naming both positions.
template <typename T>
void checkDistinct(const std::vector<T>& values,
                   const YAML::Node& list,
                   const std::string& key,
                   const std::string& source) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (values[i] == values[j]) {
        fail(source, list[i],
             "key '" + key + "[" + std::to_string(i) + "]' repeats '" + key + "[" +
                 std::to_string(j) + "]'; list each value once");
      }
    }
  }
}

std::vector<std::string> plannersOf(const YAML::Node& n,
                                    const std::string& key,
                                    const std::string& source) {
  const auto names = listAs<std::string>(n, key, source, "planner names");
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (findPlanner(names[i]) == nullptr) {
      fail(source, n[i],
           "key '" + key + "[" + std::to_string(i) + "]' must be one of " + plannerNameList() +
               ", found '" + names[i] + "'");
    }
  }
  checkDistinct(names, n, key, source);
  return names;
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// The experiment of the file: `asked`, or its `kind:` key.
ExperimentKind kindOf(const YAML::Node& root, std::optional<ExperimentKind> asked,
                      const std::string& source) {
  const YAML::Node k = root["kind"];
  if (!k) {
    if (asked) return *asked;
    throw InputError(source, "key 'kind' is missing: name the experiment (feasibility, "
                             "robustness, quality or runtime)");
  }
  const auto name = scalarAs<std::string>(k, "kind", source, "an experiment name");
  const std::optional<ExperimentKind> kind = parseExperimentKind(name);
  if (!kind) {
    fail(source, k, "key 'kind' must be feasibility, robustness, quality or runtime, found '" +
                        name + "'");
  }
  if (asked && *asked != *kind) {
    fail(source, k, "key 'kind' is '" + name + "', but the command runs " +
                        experimentKindName(*asked));
  }
  return *kind;
}

ExperimentConfig parseExperiment(const YAML::Node& root,
                                 const std::filesystem::path& yaml,
                                 std::optional<ExperimentKind> asked,
                                 const std::string& source) {
  checkKeys(root, {"kind", "mission", "base_seed", "planners", "fleet_size", "feasibility",
                   "robustness", "quality", "runtime"},
            "", source);
  ExperimentConfig c;
  const ExperimentKind kind = kindOf(root, asked, source);
  c.kind = kind;
  if (!root["mission"]) {
    throw InputError(source, "key 'mission' (path of the base mission.yaml) is required");
  }
  const auto mission = scalarAs<std::string>(root["mission"], "mission", source, "a path");
  c.mission_path = yaml.parent_path() / mission;
  std::error_code ec;
  if (mission.empty() || !std::filesystem::is_regular_file(c.mission_path, ec)) {
    fail(source, root["mission"],
         "key 'mission' = '" + mission + "': no mission file at " + c.mission_path.string());
  }
  c.mission = loadMissionConfig(c.mission_path);
  if (root["base_seed"]) {
    const YAML::Node n = root["base_seed"];
    // yaml-cpp reads "-1" as 2^64 − 1 for unsigned types; a seed is never negative.
    if (!n.IsScalar() || n.Scalar().empty() || n.Scalar().front() == '-') {
      fail(source, n, "key 'base_seed' must be a non-negative integer");
    }
    c.base_seed = scalarAs<std::uint64_t>(n, "base_seed", source, "a non-negative integer");
  }
  c.planners = plannerNames();
  if (root["planners"]) {
    c.planners = plannersOf(root["planners"], "planners", source);
  }
  int fleet = c.mission.uav_count;
  if (root["fleet_size"]) {
    fleet = scalarAs<int>(root["fleet_size"], "fleet_size", source, "an integer");
    if (fleet < 1) {
      fail(source, root["fleet_size"],
           "key 'fleet_size' must be >= 1, found " + std::to_string(fleet));
    }
  }
  c.fleet_sizes = {fleet};
  const std::string section = experimentKindName(kind);
  for (const char* s : {"feasibility", "robustness", "quality", "runtime"}) {
    checkKeys(root[s], {"times_min", "time_min", "runs", "fleet_sizes", "fault_rate_per_hour",
                        "planners"},
              s, source);
  }
  const YAML::Node e = root[section];
  if (!e) {
    throw InputError(source, "section '" + section + "' is missing");
  }
  if (e["times_min"] && e["time_min"]) {
    fail(source, e["time_min"],
         "keys '" + section + ".times_min' and '" + section + ".time_min': give one, not both");
  }
  if (!e["times_min"] && !e["time_min"]) {
    throw InputError(source, "key '" + section + ".times_min' is required");
  }
  // (No Node reassignment: yaml-cpp's Node::operator= writes through to the referenced node.)
  const bool single = !e["times_min"];
  const std::string times_key = section + (single ? ".time_min" : ".times_min");
  const YAML::Node times_node = single ? e["time_min"] : e["times_min"];
  if (single) {
    c.times_min = {scalarAs<double>(times_node, times_key, source, "minutes")};
  } else {
    c.times_min = listAs<double>(times_node, times_key, source, "minutes");
    checkDistinct(c.times_min, times_node, times_key, source);
  }
  const double endurance_min = c.mission.endurance_s / 60.0;
  for (std::size_t i = 0; i < c.times_min.size(); ++i) {
    const double t = c.times_min[i];
    if (!(t > 0.0) || !(t <= endurance_min)) {
      const bool list = times_node.IsSequence();
      fail(source, list ? times_node[i] : times_node,
           "key '" + times_key + (list ? "[" + std::to_string(i) + "]" : "") +
               "' must be > 0 and at most the mission's endurance 'fleet.endurance_h' (" +
               num(endurance_min) + " min), found " + num(t));
    }
  }
  if (e["runs"]) {
    c.runs = scalarAs<int>(e["runs"], section + ".runs", source, "an integer");
    if (c.runs < 1) {
      fail(source, e["runs"],
           "key '" + section + ".runs' must be >= 1, found " + std::to_string(c.runs));
    }
  }
  if (e["fleet_sizes"]) {
    const YAML::Node n = e["fleet_sizes"];
    const std::string key = section + ".fleet_sizes";
    c.fleet_sizes = listAs<int>(n, key, source, "integers");
    for (std::size_t i = 0; i < c.fleet_sizes.size(); ++i) {
      if (c.fleet_sizes[i] < 1) {
        fail(source, n[i],
             "key '" + key + "[" + std::to_string(i) + "]' must be >= 1, found " +
                 std::to_string(c.fleet_sizes[i]));
      }
    }
    checkDistinct(c.fleet_sizes, n, key, source);
  }
  if (e["planners"]) {
    c.planners = plannersOf(e["planners"], section + ".planners", source);
  }
  if (e["fault_rate_per_hour"]) {
    const std::string key = section + ".fault_rate_per_hour";
    const double rate = scalarAs<double>(e["fault_rate_per_hour"], key, source, "a number");
    if (!(rate > 0.0) || !std::isfinite(rate)) {
      fail(source, e["fault_rate_per_hour"],
           "key '" + key + "' must be a finite rate > 0 [1/h] (leave it out for the mission's "
           "own faults), found " + num(rate));
    }
    c.fault_rate_per_hour = rate;
  }
  return c;
}

}  // namespace

ExperimentConfig loadExperimentConfig(const std::filesystem::path& yaml,
                                      std::optional<ExperimentKind> kind) {
  const std::string source = yaml.string();
  const YAML::Node root = geometry::loadYamlFile(yaml);
  if (!root.IsMap()) {
    throw InputError(source, "the experiment file must be a YAML mapping (mission, planners, "
                             "one section per experiment)");
  }
  // yaml-cpp throws from conversions in unusual documents (e.g. a mapping used as a key);
  // those are still the user's file to fix.
  try {
    geometry::rejectDuplicateYamlKeys(root, source);
    return parseExperiment(root, yaml, kind, source);
  } catch (const YAML::Exception& e) {
    const std::string where = e.mark.is_null() ? source
                                               : source + ":" + std::to_string(e.mark.line + 1) +
                                                     ":" + std::to_string(e.mark.column + 1);
    throw InputError(where, "unexpected YAML structure (" + e.msg + ")");
  }
}

void validateExperimentConfig(const ExperimentConfig& c, const std::string& source) {
  const std::string section = experimentKindName(c.kind);
  auto bad = [&](const std::string& key, const std::string& msg) {
    throw InputError(source, "'" + key + "' " + msg);
  };
  auto distinct = [&](const auto& v, const std::string& key) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (v[i] == v[j]) {
          bad(key, "lists entry " + std::to_string(j) + " twice (again at " + std::to_string(i) +
                       "); list each value once");
        }
      }
    }
  };
  if (c.runs < 1) {
    bad(section + ".runs", "must be >= 1, found " + std::to_string(c.runs));
  }
  if (c.planners.empty()) {
    bad("planners", "must name at least one planner");
  }
  distinct(c.planners, "planners");
  if (c.fleet_sizes.empty()) {
    bad(section + ".fleet_sizes", "must list at least one fleet size");
  }
  for (const int n : c.fleet_sizes) {
    if (n < 1) {
      bad(section + ".fleet_sizes", "must be >= 1, found " + std::to_string(n));
    }
  }
  distinct(c.fleet_sizes, section + ".fleet_sizes");
  if (c.times_min.empty()) {
    bad(section + ".times_min", "must list at least one mission time");
  }
  const double endurance_min = c.mission.endurance_s / 60.0;
  for (const double t : c.times_min) {
    if (!(t > 0.0) || !(t <= endurance_min)) {
      bad(section + ".times_min",
          "must be > 0 and at most the mission's endurance 'fleet.endurance_h' (" +
              num(endurance_min) + " min), found " + num(t));
    }
  }
  distinct(c.times_min, section + ".times_min");
  if (c.fault_rate_per_hour &&
      (!(*c.fault_rate_per_hour > 0.0) || !std::isfinite(*c.fault_rate_per_hour))) {
    bad(section + ".fault_rate_per_hour",
        "must be a finite rate > 0 [1/h], found " + num(*c.fault_rate_per_hour));
  }
}

std::string resolvedExperimentYaml(const ExperimentConfig& c) {
  std::ostringstream s;
  s << "# The exact configuration of this run (after command-line overrides).\n";
  s << "kind: " << experimentKindName(c.kind) << "\n";
  s << "mission: mission.yaml\nbase_seed: " << c.base_seed << "\nplanners: [";
  for (std::size_t i = 0; i < c.planners.size(); ++i) {
    s << (i ? ", " : "") << c.planners[i];
  }
  s << "]\n" << experimentKindName(c.kind) << ":\n  runs: " << c.runs
    << "\n  times_min: [";
  for (std::size_t i = 0; i < c.times_min.size(); ++i) {
    s << (i ? ", " : "") << c.times_min[i];
  }
  s << "]\n  fleet_sizes: [";
  for (std::size_t i = 0; i < c.fleet_sizes.size(); ++i) {
    s << (i ? ", " : "") << c.fleet_sizes[i];
  }
  s << "]\n";
  if (c.fault_rate_per_hour) {
    s << "  fault_rate_per_hour: " << std::setprecision(17) << *c.fault_rate_per_hour << "\n";
  }
  return s.str();
}

}  // namespace deroa::planner
