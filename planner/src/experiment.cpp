// SPDX-License-Identifier: MIT
#include "deroa/planner/experiment.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/yaml_checks.hpp"
#include "deroa/planner/planner.hpp"
#include "deroa/planner/planner_registry.hpp"
#include "deroa/planner/statistics.hpp"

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

// ---------------------------------------------------------------------------------------------
// experiment.yaml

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

ExperimentConfig parseExperiment(const YAML::Node& root,
                                 const std::filesystem::path& yaml,
                                 ExperimentKind kind,
                                 const std::string& source) {
  checkKeys(root, {"mission", "base_seed", "planners", "fleet_size", "feasibility", "robustness",
                   "quality", "runtime"},
            "", source);
  ExperimentConfig c;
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

ExperimentConfig loadExperimentConfig(const std::filesystem::path& yaml, ExperimentKind kind) {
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

// ---------------------------------------------------------------------------------------------
// Runs

std::vector<RunSpec> experimentRuns(const ExperimentConfig& c) {
  std::vector<RunSpec> out;
  for (const int n : c.fleet_sizes) {
    for (const double t : c.times_min) {
      for (int r = 0; r < c.runs; ++r) {
        for (const std::string& k : c.planners) {
          RunSpec s;
          s.index = static_cast<int>(out.size());
          s.planner = k;
          s.uav_count = n;
          s.time_min = t;
          s.run = r;
          s.seed = c.base_seed + static_cast<std::uint64_t>(r);
          out.push_back(s);
        }
      }
    }
  }
  return out;
}

std::vector<RunSpec> shardRuns(const std::vector<RunSpec>& runs, int shard, int shard_count) {
  std::vector<RunSpec> out;
  for (const RunSpec& r : runs) {
    if (r.index % shard_count == shard) {
      out.push_back(r);
    }
  }
  return out;
}

MissionConfig runMission(const ExperimentConfig& c, const RunSpec& run) {
  MissionConfig m = c.mission;
  m.planner.kind = run.planner;
  m.seed = run.seed;
  m.duration_s = run.time_min * 60.0;
  m.duration_steps.reset();
  if (m.uav_count != run.uav_count) {
    m.uav_count = run.uav_count;
    m.starts.clear();  // spread from the base instead
  }
  if (c.fault_rate_per_hour) {
    m.fault_mode = FaultMode::Random;
    m.fault_rate_per_hour = *c.fault_rate_per_hour;
    m.scheduled_faults.clear();
  } else {
    // Scheduled faults naming UAVs beyond the fleet are dropped.
    std::vector<ScheduledFault> kept;
    for (const auto& f : m.scheduled_faults) {
      if (f.uav <= m.uav_count) {
        kept.push_back(f);
      }
    }
    m.scheduled_faults = kept;
  }
  return m;
}

RunRecord recordOf(const RunSpec& spec, const MissionResult& r) {
  const Metrics& m = r.metrics;
  RunRecord o;
  o.spec = spec;
  o.coverage = m.coverage;
  o.coverage_working = m.coverage_working;
  o.high_prob_coverage = m.high_prob_coverage;
  o.high_prob_coverage_working = m.high_prob_coverage_working;
  o.discovery_probability = m.discovery_probability;
  o.discovery_probability_working = m.discovery_probability_working;
  o.coverage_swath_bound = m.coverage_bound;
  o.discovery_best_cells_bound = m.discovery_bound;
  o.targets_found = m.targets_found;
  o.targets_total = m.targets_total;
  o.faulty = m.faulty_count;
  for (const auto& u : r.uavs) {
    o.stopped_early += u.stopped_early ? 1 : 0;
  }
  o.turns_before = m.turns_before;
  o.turns_after = m.turns_after;
  o.path_length_km = m.path_length_m / 1000.0;
  o.reward_evaluations = m.timing.reward_evaluations;
  o.wall_s = m.timing.mission_ms / 1000.0;
  return o;
}

std::vector<RunRecord> runExperiment(const PlanningMap& map,
                                     const ExperimentConfig& config,
                                     const std::vector<RunSpec>& runs,
                                     int jobs,
                                     const std::function<void(int, int)>& done) {
  std::vector<RunRecord> out(runs.size());
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  int finished = 0;
  std::exception_ptr error;
  auto worker = [&] {
    while (true) {
      const std::size_t i = next.fetch_add(1);
      if (i >= runs.size()) {
        return;
      }
      try {
        const MissionResult r = planMission(map, runMission(config, runs[i]));
        out[i] = recordOf(runs[i], r);
      } catch (...) {
        const std::lock_guard<std::mutex> g(lock);
        if (!error) {
          error = std::current_exception();
        }
        next = runs.size();
        return;
      }
      const std::lock_guard<std::mutex> g(lock);
      ++finished;
      if (done) {
        done(finished, static_cast<int>(runs.size()));
      }
    }
  };
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(runs.size())));
  if (n == 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (int t = 0; t < n; ++t) {
      threads.emplace_back(worker);
    }
    for (auto& t : threads) {
      t.join();
    }
  }
  if (error) {
    std::rethrow_exception(error);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// CSV

namespace {

const char* kCsvHeader =
    "index,planner,uav_count,mission_min,run,seed,coverage,coverage_working,high_prob_coverage,"
    "high_prob_coverage_working,discovery_probability,discovery_probability_working,"
    "coverage_swath_bound,discovery_best_cells_bound,targets_found,targets_total,faulty,stopped_early,turns_before,turns_after,path_length_km,"
    "reward_evaluations,wall_s";

const std::size_t kCsvFields =
    static_cast<std::size_t>(std::count(kCsvHeader, kCsvHeader + std::strlen(kCsvHeader), ',')) + 1;

std::string g17(double v) {
  char b[64];
  std::snprintf(b, sizeof(b), "%.17g", v);
  return b;
}

}  // namespace

std::string recordsToCsv(const std::vector<RunRecord>& records) {
  std::ostringstream s;
  s << kCsvHeader << "\n";
  for (const RunRecord& r : records) {
    s << r.spec.index << ',' << r.spec.planner << ',' << r.spec.uav_count << ','
      << g17(r.spec.time_min) << ',' << r.spec.run << ',' << r.spec.seed << ',' << g17(r.coverage)
      << ',' << g17(r.coverage_working) << ',' << g17(r.high_prob_coverage) << ','
      << g17(r.high_prob_coverage_working) << ',' << g17(r.discovery_probability) << ','
      << g17(r.discovery_probability_working) << ',' << g17(r.coverage_swath_bound) << ','
      << g17(r.discovery_best_cells_bound) << ',' << r.targets_found << ',' << r.targets_total
      << ',' << r.faulty << ',' << r.stopped_early << ',' << r.turns_before << ','
      << r.turns_after << ',' << g17(r.path_length_km) << ',' << r.reward_evaluations << ','
      << g17(r.wall_s) << "\n";
  }
  return s.str();
}

std::vector<RunRecord> recordsFromCsv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kCsvHeader) {
    throw InputError(source, "not a deroa experiment CSV (unexpected header line)");
  }
  std::vector<RunRecord> out;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) {
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) {
      f.push_back(cell);
    }
    const std::string where = source + ":" + std::to_string(line_no);
    if (f.size() != kCsvFields) {
      throw InputError(where, "expected " + std::to_string(kCsvFields) +
                                  " comma-separated fields, found " + std::to_string(f.size()));
    }
    try {
      RunRecord r;
      std::size_t i = 0;
      r.spec.index = std::stoi(f[i++]);
      if (findPlanner(f[i]) == nullptr) {
        throw InputError(where, "unknown planner '" + f[i] + "'");
      }
      r.spec.planner = f[i++];
      r.spec.uav_count = std::stoi(f[i++]);
      r.spec.time_min = std::stod(f[i++]);
      r.spec.run = std::stoi(f[i++]);
      r.spec.seed = std::stoull(f[i++]);
      r.coverage = std::stod(f[i++]);
      r.coverage_working = std::stod(f[i++]);
      r.high_prob_coverage = std::stod(f[i++]);
      r.high_prob_coverage_working = std::stod(f[i++]);
      r.discovery_probability = std::stod(f[i++]);
      r.discovery_probability_working = std::stod(f[i++]);
      r.coverage_swath_bound = std::stod(f[i++]);
      r.discovery_best_cells_bound = std::stod(f[i++]);
      r.targets_found = std::stoi(f[i++]);
      r.targets_total = std::stoi(f[i++]);
      r.faulty = std::stoi(f[i++]);
      r.stopped_early = std::stoi(f[i++]);
      r.turns_before = std::stoi(f[i++]);
      r.turns_after = std::stoi(f[i++]);
      r.path_length_km = std::stod(f[i++]);
      r.reward_evaluations = std::stoll(f[i++]);
      r.wall_s = std::stod(f[i++]);
      out.push_back(r);
    } catch (const std::logic_error&) {
      throw InputError(where, "a field is not a number");
    }
  }
  return out;
}

std::vector<RunRecord> mergeRecords(std::vector<std::vector<RunRecord>> parts,
                                    const std::string& source) {
  std::vector<RunRecord> all;
  for (auto& p : parts) {
    all.insert(all.end(), p.begin(), p.end());
  }
  std::sort(all.begin(), all.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.spec.index < b.spec.index; });
  for (std::size_t i = 1; i < all.size(); ++i) {
    if (all[i].spec.index == all[i - 1].spec.index) {
      throw InputError(source, "run " + std::to_string(all[i].spec.index) +
                                   " appears in more than one shard");
    }
  }
  return all;
}

// ---------------------------------------------------------------------------------------------
// Markdown

namespace {

/// The paper's published numbers (Tables 1–3; feasibility from section 4.3.1), GS/PSO/DEROA.
struct PaperRow {
  double time;
  double gs_mean, gs_var, pso_mean, pso_var, deroa_mean, deroa_var;
};
const std::vector<PaperRow> kTable1{{30, 0.34, 4.42e-3, 0.63, 4.83e-3, 0.70, 4.05e-3},
                                    {40, 0.40, 4.68e-3, 0.77, 6.36e-3, 0.82, 2.20e-3},
                                    {50, 0.45, 2.79e-3, 0.85, 2.95e-3, 0.87, 2.69e-3},
                                    {60, 0.50, 2.83e-3, 0.89, 2.13e-3, 0.91, 2.09e-3},
                                    {70, 0.53, 6.09e-3, 0.95, 6.73e-4, 0.94, 2.37e-3},
                                    {80, 0.59, 7.60e-3, 0.95, 7.38e-4, 0.97, 4.48e-4}};
const std::vector<PaperRow> kTable2{{50, 0.30, 3.34e-4, 0.39, 1.43e-4, 0.40, 1.22e-4},
                                    {70, 0.38, 2.51e-4, 0.47, 9.43e-5, 0.48, 1.93e-4},
                                    {90, 0.42, 1.86e-4, 0.53, 1.91e-5, 0.54, 1.11e-4},
                                    {110, 0.46, 2.72e-4, 0.57, 5.87e-5, 0.58, 1.72e-4},
                                    {130, 0.50, 1.63e-4, 0.60, 5.83e-5, 0.61, 4.87e-5},
                                    {150, 0.52, 2.60e-4, 0.61, 3.15e-5, 0.62, 2.67e-5}};
// Table 3: mean runtime [s] (no variances).
const std::vector<PaperRow> kTable3{
    {20, 0.26, 0, 0.39, 0, 0.48, 0},    {50, 0.72, 0, 0.94, 0, 1.12, 0},
    {80, 1.23, 0, 1.52, 0, 2.09, 0},    {110, 1.64, 0, 2.37, 0, 2.56, 0},
    {140, 2.00, 0, 3.64, 0, 4.42, 0},   {170, 3.38, 0, 3.84, 0, 4.21, 0},
    {200, 4.17, 0, 4.56, 0, 5.24, 0},   {230, 5.75, 0, 7.76, 0, 9.12, 0},
    {260, 6.99, 0, 9.78, 0, 10.63, 0},  {290, 7.88, 0, 10.89, 0, 12.81, 0}};

const std::string& title(const std::string& planner) {
  return plannerEntry(planner).title;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

std::string meanVar(const std::vector<double>& x) {
  if (x.empty()) {
    return "–";
  }
  return fmt("%.3f", mean(x)) + " ± (" + fmt("%.2e", sampleVariance(x)) + ")";
}

using Metric = double (*)(const RunRecord&);

const PaperRow* paperRow(const std::vector<PaperRow>* table, double t) {
  if (table == nullptr) {
    return nullptr;
  }
  for (const auto& r : *table) {
    if (std::abs(r.time - t) < 1e-9) {
      return &r;
    }
  }
  return nullptr;
}

/// What one table shows: a metric per run, how to compare it, and what to put beside ours.
struct TableSpec {
  TableSpec(std::string heading_, Metric metric_, bool with_variance_ = true,
            bool higher_is_better_ = true)
      : heading(std::move(heading_)),
        metric(metric_),
        with_variance(with_variance_),
        higher_is_better(higher_is_better_) {}
  TableSpec& withPaper(const std::vector<PaperRow>& rows) {
    paper = &rows;
    return *this;
  }
  TableSpec& withLimit(Metric per_run, std::string title_) {
    bound = per_run;
    bound_title = std::move(title_);
    return *this;
  }

  std::string heading;
  Metric metric;
  bool with_variance;
  bool higher_is_better;
  const std::vector<PaperRow>* paper = nullptr;  ///< the paper's GS/PSO/DEROA columns
  Metric bound = nullptr;  ///< a physical limit per run; the table shows its maximum per row
  std::string bound_title;
};

/// One table: rows = (fleet, time), ours per planner, the limit, p-values vs DEROA, paper columns.
std::string comparisonTable(const ExperimentConfig& c,
                            const std::vector<RunRecord>& records,
                            const TableSpec& t,
                            std::vector<std::string>& honesty) {
  std::ostringstream s;
  s << "### " << t.heading << "\n\n| UAVs | Time [min] |";
  for (const std::string& k : c.planners) {
    s << ' ' << title(k) << " (ours) |";
  }
  if (t.bound != nullptr) {
    s << ' ' << t.bound_title << " |";
  }
  const bool has_deroa =
      std::find(c.planners.begin(), c.planners.end(), defaultPlannerName()) != c.planners.end();
  if (has_deroa) {
    for (const std::string& k : c.planners) {
      if (k != defaultPlannerName()) {
        s << " p DEROA vs " << title(k) << " |";
      }
    }
  }
  if (t.paper != nullptr) {
    s << " GS (paper) | PSO (paper) | DEROA (paper) |";
  }
  s << "\n|---|---|";
  const std::size_t cols = c.planners.size() * (has_deroa ? 2 : 1) - (has_deroa ? 1 : 0) +
                           (t.bound != nullptr ? 1 : 0) + (t.paper != nullptr ? 3 : 0);
  for (std::size_t i = 0; i < cols; ++i) {
    s << "---|";
  }
  s << "\n";
  for (const int n : c.fleet_sizes) {
    for (const double time : c.times_min) {
      std::map<std::string, std::vector<double>> values;
      std::optional<double> limit;
      for (const RunRecord& r : records) {
        if (r.spec.uav_count == n && std::abs(r.spec.time_min - time) < 1e-9) {
          values[r.spec.planner].push_back(t.metric(r));
          if (t.bound != nullptr) limit = std::max(limit.value_or(0.0), t.bound(r));
        }
      }
      s << "| " << n << " | " << fmt("%g", time) << " |";
      for (const std::string& k : c.planners) {
        const auto& v = values[k];
        s << ' ' << (t.with_variance ? meanVar(v) : (v.empty() ? "–" : fmt("%.3f", mean(v))))
          << " |";
      }
      if (t.bound != nullptr) {
        s << ' ' << (limit ? fmt("%.3f", *limit) : "–") << " |";
      }
      if (has_deroa) {
        const auto& d = values[defaultPlannerName()];
        for (const std::string& k : c.planners) {
          if (k == defaultPlannerName()) {
            continue;
          }
          const WelchResult w = welchTTest(d, values[k]);
          if (!w.valid) {
            s << " – |";
            continue;
          }
          // Welch's test is undefined without spread: no p-value and no significance claimed.
          const bool sig = !w.no_variance && w.p_value < 0.05;
          const double diff = mean(d) - mean(values[k]);
          const bool deroa_better = t.higher_is_better ? diff > 0 : diff < 0;
          std::string cell = w.no_variance ? "n/a (no variance)" : fmt("%.3g", w.p_value);
          if (sig) {
            cell = "**" + cell + "** " + (deroa_better ? "(DEROA better)" : "(DEROA worse)");
          }
          s << ' ' << cell << " |";
          // Ties are listed too: "not ahead" includes level (e.g. identical runs).
          if (diff == 0.0) {
            honesty.push_back(t.heading + ", " + std::to_string(n) + " UAVs, " + fmt("%g", time) +
                              " min: DEROA " + fmt("%.4g", mean(d)) + " = " + title(k) + " " +
                              fmt("%.4g", mean(values[k])) + " (tie)");
          } else if (!deroa_better) {
            honesty.push_back(t.heading + ", " + std::to_string(n) + " UAVs, " + fmt("%g", time) +
                              " min: DEROA " + fmt("%.4g", mean(d)) + " vs " + title(k) + " " +
                              fmt("%.4g", mean(values[k])) +
                              (w.no_variance ? " (every run the same: no variance)"
                               : sig ? " (significant, p = " + fmt("%.3g", w.p_value) + ")"
                                     : " (not significant)"));
          }
        }
      }
      if (t.paper != nullptr) {
        const PaperRow* p = paperRow(t.paper, time);
        auto cell = [&](double m, double v) {
          return t.with_variance ? fmt("%.2f", m) + " ± (" + fmt("%.2e", v) + ")" : fmt("%.2f", m);
        };
        if (p != nullptr) {
          s << ' ' << cell(p->gs_mean, p->gs_var) << " | " << cell(p->pso_mean, p->pso_var)
            << " | " << cell(p->deroa_mean, p->deroa_var) << " |";
        } else {
          s << " – | – | – |";
        }
      }
      s << "\n";
    }
  }
  s << "\n";
  return s.str();
}

}  // namespace

std::string experimentMarkdown(const ExperimentConfig& c, const std::vector<RunRecord>& records) {
  std::ostringstream s;
  const MissionConfig& m = c.mission;
  s << "# deroa experiment: " << experimentKindName(c.kind) << "\n\n";
  s << "Scenario: " << c.mission_path.filename().string() << ", fleet ";
  for (std::size_t i = 0; i < c.fleet_sizes.size(); ++i) {
    s << (i ? ", " : "") << c.fleet_sizes[i];
  }
  s << " UAVs, " << c.runs << " runs per cell (seeds " << c.base_seed << ".."
    << c.base_seed + static_cast<std::uint64_t>(c.runs) - 1
    << ", the same seeds — targets and faults — for every planner), faults: "
    << (c.fault_rate_per_hour ? "random, " + fmt("%g", *c.fault_rate_per_hour) + " per UAV-hour"
                              : std::string(m.fault_mode == FaultMode::None ? "none"
                                                                            : "from the mission"))
    << ". DE population " << m.planner.de.population << " × (generations " << m.planner.de.generations
    << " + 1) fitness calls per UAV per cycle; PSO swarm " << m.planner.de.population << " × (iterations "
    << m.planner.de.generations << " + 1): the same fitness calls (each optimizer's plan cache answers "
    << "repeats, so runs.csv's reward_evaluations differ). GS scores 3 one-step turns; the "
    << "lawnmower makes none.\n\n"
    << "Cells: ours as mean ± (sample variance, n − 1); p = two-sided Welch t-test of DEROA vs "
       "that planner, **bold** when p < 0.05 (α = 0.05). Limits: the most any run of the row "
       "could reach with the tracks it flew — swath limit = (first footprint + one leading "
       "edge per step, per UAV) / enterable cells; best-cells limit = prior mass of that many "
       "best cells. Paper columns: the published GS/PSO/DEROA numbers (different map, fleet "
       "size not stated).\n\n";
  std::vector<std::string> honesty;
  auto cov = [](const RunRecord& r) { return r.coverage; };
  auto cov_bound = [](const RunRecord& r) { return r.coverage_swath_bound; };
  auto hp = [](const RunRecord& r) { return r.high_prob_coverage; };
  auto covw = [](const RunRecord& r) { return r.coverage_working; };
  auto disc = [](const RunRecord& r) { return r.discovery_probability; };
  auto disc_bound = [](const RunRecord& r) { return r.discovery_best_cells_bound; };
  auto found = [](const RunRecord& r) { return static_cast<double>(r.targets_found); };
  auto wall = [](const RunRecord& r) { return r.wall_s; };
  auto turns = [](const RunRecord& r) { return static_cast<double>(r.turns_before); };
  auto turns_after = [](const RunRecord& r) { return static_cast<double>(r.turns_after); };
  auto stopped = [](const RunRecord& r) { return static_cast<double>(r.stopped_early); };
  const std::string kSwath = "Swath limit (max over runs)";
  std::vector<TableSpec> tables;
  switch (c.kind) {
    case ExperimentKind::Robustness:
      tables.push_back(TableSpec("Table 1: grid coverage rate (Eq. 8, fleet)", cov)
                           .withPaper(kTable1)
                           .withLimit(cov_bound, kSwath));
      tables.emplace_back("High-probability coverage (prior p > 0.6)", hp);
      break;
    case ExperimentKind::Quality:
      tables.push_back(TableSpec("Table 2: maximum target discovery probability (Eq. 9)", disc)
                           .withPaper(kTable2)
                           .withLimit(disc_bound, "Best-cells limit (max over runs)"));
      tables.emplace_back("Ground-truth targets found (of " + std::to_string(m.target_count) + ")",
                          found);
      break;
    case ExperimentKind::Runtime:
      tables.push_back(
          TableSpec("Table 3: mean wall time per mission [s]", wall, false, false).withPaper(kTable3));
      break;
    case ExperimentKind::Feasibility:
      tables.push_back(
          TableSpec("Grid coverage rate (paper: 0.44 / 0.90 / 0.97 for 2 / 5 / 10 UAVs)", cov)
              .withLimit(cov_bound, kSwath));
      tables.emplace_back("High-probability coverage (prior p > 0.6)", hp);
      tables.emplace_back("Non-faulty UAV task coverage", covw);
      tables.emplace_back("Turns (±45°) before simplification, fleet", turns, false, false);
      tables.emplace_back("Turns after path simplification, fleet", turns_after, false, false);
      break;
  }
  tables.emplace_back("UAVs that stopped early (boxed in)", stopped, false, false);
  for (const TableSpec& t : tables) {
    s << comparisonTable(c, records, t, honesty);
  }
  s << "## Where DEROA does not come out ahead\n\n";
  if (honesty.empty()) {
    s << "Nowhere in these tables.\n";
  }
  for (const auto& h : honesty) {
    s << "- " << h << "\n";
  }
  return s.str();
}

}  // namespace deroa::planner
