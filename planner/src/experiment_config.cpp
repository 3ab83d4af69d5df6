// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/yaml_section.hpp"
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
    case ExperimentKind::Scaling:
      return "scaling";
  }
  return "robustness";
}

std::optional<ExperimentKind> parseExperimentKind(const std::string& name) {
  for (const ExperimentKind k :
       {ExperimentKind::Feasibility, ExperimentKind::Robustness, ExperimentKind::Quality,
        ExperimentKind::Runtime, ExperimentKind::Scaling}) {
    if (name == experimentKindName(k)) {
      return k;
    }
  }
  return std::nullopt;
}

namespace {

using geometry::formatNumber;
using geometry::YamlSection;

const char* const kSections[] = {"feasibility", "robustness", "quality", "runtime", "scaling"};
const char* const kKindList = "feasibility, robustness, quality, runtime or scaling";

/// A list of distinct values: a repeated entry would put the same seeds twice into one table
/// cell (or one column twice); refused, naming both positions.
template <typename T>
void checkDistinct(const std::vector<T>& values, const std::vector<YAML::Node>& nodes,
                   const YamlSection& s, const std::string& key) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (values[i] == values[j]) {
        s.failAt(
            nodes[i], s.keyPath(key) + "[" + std::to_string(i) + "]",
            "repeats '" + s.keyPath(key) + "[" + std::to_string(j) + "]'; list each value once");
      }
    }
  }
}

/// "file:line:col" of `n` (the file alone when the node has no position).
std::string positionOf(const YamlSection& s, const YAML::Node& n) {
  const YAML::Mark m = n.IsDefined() ? n.Mark() : YAML::Mark::null_mark();
  if (m.line < 0) return s.source();
  return s.source() + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

/// A list of whole numbers in [1, max], each remembered with its position in `positions`.
std::vector<int> countsOf(const YamlSection& e, const std::string& key, long long max,
                          std::map<std::string, std::string>& positions) {
  const std::vector<YAML::Node> nodes = e.list(key, "integers");
  std::vector<int> out;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string at = e.keyPath(key) + "[" + std::to_string(i) + "]";
    const long long n = e.integerAt(nodes[i], at);
    if (n < 1 || n > max) {
      e.failAt(nodes[i], at,
               "must be >= 1" + (max < 1000000 ? " and <= " + std::to_string(max) : std::string()) +
                   ", found " + std::to_string(n));
    }
    out.push_back(static_cast<int>(n));
    positions[at] = positionOf(e, nodes[i]);
  }
  checkDistinct(out, nodes, e, key);
  return out;
}

std::vector<std::string> plannersOf(const YamlSection& s, const std::string& key) {
  const std::vector<YAML::Node> nodes = s.list(key, "planner names");
  std::vector<std::string> names;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string at = s.keyPath(key) + "[" + std::to_string(i) + "]";
    names.push_back(s.textAt(nodes[i], at));
    if (findPlanner(names.back()) == nullptr) {
      s.failAt(nodes[i], at,
               "must be one of " + plannerNameList() + ", found '" + names.back() + "'");
    }
  }
  checkDistinct(names, nodes, s, key);
  return names;
}

/// The experiment of the file: `asked`, or its `kind:` key.
ExperimentKind kindOf(const YamlSection& root, std::optional<ExperimentKind> asked) {
  const auto name = root.text("kind");
  if (!name) {
    if (asked) return *asked;
    throw InputError(root.source(),
                     std::string("key 'kind' is missing: name the experiment (") + kKindList + ")");
  }
  const std::optional<ExperimentKind> kind = parseExperimentKind(*name);
  if (!kind) {
    root.failKey("kind", std::string("must be ") + kKindList + ", found '" + *name + "'");
  }
  if (asked && *asked != *kind) {
    root.failKey("kind", "is '" + *name + "', but the command runs " + experimentKindName(*asked));
  }
  return *kind;
}

/// The longest mission time a fleet flies [min]: the shortest endurance of its vehicles, or no
/// limit when they return to base and fly several sorties.
double longestTimeMin(const MissionConfig& mission) {
  if (mission.return_to_base) return std::numeric_limits<double>::infinity();
  double shortest = mission.endurance_s;
  for (int g = 0; g < groupCount(mission); ++g) {
    shortest = std::min(shortest, groupConfig(mission, g).endurance_s);
  }
  return shortest / 60.0;
}

/// The mission times of a section: `times_min: [..]` or `time_min: t`, each > 0 and within the
/// mission's endurance.
std::vector<double> timesOf(const YamlSection& e, double endurance_min) {
  if (e.has("times_min") && e.has("time_min")) {
    e.failKey("time_min", "and '" + e.keyPath("times_min") + "': give one, not both");
  }
  if (!e.has("times_min") && !e.has("time_min")) e.failKey("times_min", "is required");
  const bool single = e.has("time_min");
  const std::string key = single ? "time_min" : "times_min";
  const std::vector<YAML::Node> nodes =
      single ? std::vector<YAML::Node>{e.get(key)} : e.list(key, "minutes");
  std::vector<double> times;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string at = e.keyPath(key) + (single ? "" : "[" + std::to_string(i) + "]");
    times.push_back(e.numberAt(nodes[i], at));
    if (!(times.back() > 0.0) || !(times.back() <= endurance_min)) {
      e.failAt(nodes[i], at,
               "must be > 0 and at most the mission's endurance 'fleet.endurance_h' (" +
                   formatNumber(endurance_min) + " min), found " + formatNumber(times.back()));
    }
  }
  checkDistinct(times, nodes, e, key);
  return times;
}

ExperimentConfig parseExperiment(const YamlSection& root, const std::filesystem::path& yaml,
                                 std::optional<ExperimentKind> asked) {
  ExperimentConfig c;
  c.kind = kindOf(root, asked);
  const auto mission = root.text("mission");
  if (!mission) {
    throw InputError(root.source(), "key 'mission' (path of the base mission.yaml) is required");
  }
  c.mission_path = yaml.parent_path() / *mission;
  std::error_code ec;
  if (mission->empty() || !std::filesystem::is_regular_file(c.mission_path, ec)) {
    root.failKey("mission", "= '" + *mission + "': no mission file at " + c.mission_path.string());
  }
  c.mission = loadMissionConfig(c.mission_path);
  if (const auto seed = root.unsignedInteger("base_seed")) c.base_seed = *seed;
  c.planners = root.has("planners") ? plannersOf(root, "planners") : plannerNames();
  int fleet = c.mission.uav_count;
  root.read("fleet_size", fleet, 1);
  if (root.has("fleet_size")) c.positions["fleet_size"] = positionOf(root, root.get("fleet_size"));
  c.fleet_sizes = {fleet};
  for (const char* name : kSections) {
    const YamlSection e = root.child(name);
    const bool scaling = name == std::string("scaling");
    if (name != std::string(experimentKindName(c.kind))) {
      for (const char* k :
           {"times_min", "time_min", "runs", "fleet_sizes", "fault_rate_per_hour", "planners"}) {
        e.get(k);
      }
      if (scaling) e.get("bases");
      e.finish();
      continue;
    }
    if (!root.has(name))
      throw InputError(root.source(), "section '" + std::string(name) + "' is missing");
    c.times_min = timesOf(e, longestTimeMin(c.mission));
    e.read("runs", c.runs, 1);
    if (scaling && !e.has("fleet_sizes")) {
      e.failKey("fleet_sizes", "is required: the fleet sizes to sweep, e.g. [2, 10, 30, 100]");
    }
    if (e.has("fleet_sizes")) c.fleet_sizes = countsOf(e, "fleet_sizes", 1000000, c.positions);
    // 10000: the most bases mission.yaml's `fleet.bases: N` takes.
    if (scaling && e.has("bases")) c.bases = countsOf(e, "bases", 10000, c.positions);
    if (e.has("planners")) c.planners = plannersOf(e, "planners");
    if (const auto rate = e.number("fault_rate_per_hour")) {
      if (!(*rate > 0.0)) {
        e.failKey("fault_rate_per_hour",
                  "must be a finite rate > 0 [1/h] (leave it out for the "
                  "mission's own faults), found " +
                      formatNumber(*rate));
      }
      c.fault_rate_per_hour = *rate;
    }
    e.finish();
  }
  root.finish();
  return c;
}

}  // namespace

ExperimentConfig loadExperimentConfig(const std::filesystem::path& yaml,
                                      std::optional<ExperimentKind> kind) {
  // yaml-cpp throws from conversions in unusual documents (e.g. a mapping used as a key);
  // those are still the user's file to fix.
  try {
    return parseExperiment(YamlSection::load(yaml), yaml, kind);
  } catch (const YAML::Exception& e) {
    const std::string source = yaml.string();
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
  if (!c.mission.groups.empty() &&
      (c.fleet_sizes.size() != 1 || c.fleet_sizes.front() != c.mission.uav_count)) {
    bad(section + ".fleet_sizes",
        "must be the mission's own fleet of " + std::to_string(c.mission.uav_count) +
            " UAVs: a mixed fleet's size is the sum of its fleet.groups counts");
  }
  if (c.times_min.empty()) {
    bad(section + ".times_min", "must list at least one mission time");
  }
  const double endurance_min = longestTimeMin(c.mission);
  for (const double t : c.times_min) {
    if (!(t > 0.0) || !(t <= endurance_min)) {
      bad(section + ".times_min",
          "must be > 0 and at most the mission's endurance 'fleet.endurance_h' (" +
              formatNumber(endurance_min) + " min), found " + formatNumber(t));
    }
  }
  distinct(c.times_min, section + ".times_min");
  if (c.bases.empty()) {
    bad(section + ".bases", "must list at least one number of bases");
  }
  for (const int b : c.bases) {
    if (b < 1 || b > 10000) {
      bad(section + ".bases", "must be >= 1 and <= 10000, found " + std::to_string(b));
    }
  }
  distinct(c.bases, section + ".bases");
  if (c.kind != ExperimentKind::Scaling && c.bases != std::vector<int>{1}) {
    bad(section + ".bases",
        "is a dimension of the scaling experiment only (the others fly the "
        "mission's own bases)");
  }
  if (c.fault_rate_per_hour &&
      (!(*c.fault_rate_per_hour > 0.0) || !std::isfinite(*c.fault_rate_per_hour))) {
    bad(section + ".fault_rate_per_hour",
        "must be a finite rate > 0 [1/h], found " + formatNumber(*c.fault_rate_per_hour));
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
  s << "]\n" << experimentKindName(c.kind) << ":\n  runs: " << c.runs << "\n  times_min: [";
  for (std::size_t i = 0; i < c.times_min.size(); ++i) {
    s << (i ? ", " : "") << c.times_min[i];
  }
  s << "]\n  fleet_sizes: [";
  for (std::size_t i = 0; i < c.fleet_sizes.size(); ++i) {
    s << (i ? ", " : "") << c.fleet_sizes[i];
  }
  s << "]\n";
  if (c.kind == ExperimentKind::Scaling) {
    s << "  bases: [";
    for (std::size_t i = 0; i < c.bases.size(); ++i) {
      s << (i ? ", " : "") << c.bases[i];
    }
    s << "]\n";
  }
  if (c.fault_rate_per_hour) {
    s << "  fault_rate_per_hour: " << std::setprecision(17) << *c.fault_rate_per_hour << "\n";
  }
  return s.str();
}

}  // namespace deroa::planner
