// SPDX-License-Identifier: MIT
// The paper's section-4 experiments as independent, seeded runs (OMPL-benchmark style):
// a run list, shards of it, a parallel runner, CSV records and Markdown tables.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/mission_result.hpp"

namespace deroa::planner {

enum class ExperimentKind { Feasibility, Robustness, Quality, Runtime };

const char* experimentKindName(ExperimentKind kind);
std::optional<ExperimentKind> parseExperimentKind(const std::string& name);

/// One experiment, resolved: which planners, fleet sizes and mission times, how many runs.
struct ExperimentConfig {
  ExperimentKind kind = ExperimentKind::Robustness;
  MissionConfig mission;                 ///< the base scenario (experiment.yaml `mission:`)
  std::filesystem::path mission_path;    ///< where it was read from
  std::uint64_t base_seed = 1000;        ///< run r uses seed base_seed + r (same for all planners)
  std::vector<std::string> planners;  ///< names of plannerRegistry()
  std::vector<int> fleet_sizes;          ///< one entry except for feasibility
  std::vector<double> times_min;         ///< mission times [min]
  int runs = 25;
  std::optional<double> fault_rate_per_hour;  ///< random faults instead of the mission's faults
};

/// Reads experiment.yaml (schema in planner/README.md) for one experiment; strict like
/// mission.yaml (unknown keys are errors). `mission:` is a path relative to the YAML file.
ExperimentConfig loadExperimentConfig(const std::filesystem::path& yaml, ExperimentKind kind);

/// The loader's value checks, for a config changed after loading (command-line overrides such
/// as --runs and --times): runs ≥ 1; planners, fleet sizes and times non-empty and without
/// repeats; fleet sizes ≥ 1; every time > 0 and within the mission's endurance; a fault rate
/// > 0 and finite. Throws InputError naming `source` and the field. (loadExperimentConfig
/// already applies them with file positions.)
void validateExperimentConfig(const ExperimentConfig& config, const std::string& source);

/// One run of an experiment.
struct RunSpec {
  int index = 0;  ///< position in the full run list
  std::string planner;  ///< a name of plannerRegistry()
  int uav_count = 0;
  double time_min = 0.0;
  int run = 0;  ///< 0 .. runs − 1
  std::uint64_t seed = 0;
};

/// All runs in a fixed order: fleet size, mission time, run, planner (innermost).
std::vector<RunSpec> experimentRuns(const ExperimentConfig& config);

/// The deterministic slice i of n (0-based i < n): runs with index % n == i.
std::vector<RunSpec> shardRuns(const std::vector<RunSpec>& runs, int shard, int shard_count);

/// The mission of one run: base scenario, planner, fleet size, time, seed, faults.
MissionConfig runMission(const ExperimentConfig& config, const RunSpec& run);

/// What one run measured (a CSV row).
struct RunRecord {
  RunSpec spec;
  double coverage = 0.0;
  double coverage_working = 0.0;
  double high_prob_coverage = 0.0;
  double high_prob_coverage_working = 0.0;
  double discovery_probability = 0.0;
  double discovery_probability_working = 0.0;
  double coverage_swath_bound = 0.0;        ///< Metrics::coverage_bound: the most these tracks could cover
  double discovery_best_cells_bound = 0.0;  ///< Metrics::discovery_bound: prior mass of that many best cells
  int targets_found = 0;
  int targets_total = 0;
  int faulty = 0;
  int stopped_early = 0;
  int turns_before = 0;
  int turns_after = 0;
  double path_length_km = 0.0;
  std::int64_t reward_evaluations = 0;
  double wall_s = 0.0;  ///< whole planMission [s]; the only column that varies between repeats
};

RunRecord recordOf(const RunSpec& spec, const MissionResult& result);

/// Runs `runs` on `jobs` threads (≥ 1). Records come back in the order of `runs` whatever
/// `jobs` is, and each run depends only on its own seed, so results do not depend on `jobs`
/// (except wall_s). `done(k, n)` is called after each run, serialized (under a lock), possibly
/// from a worker thread.
std::vector<RunRecord> runExperiment(const PlanningMap& map,
                                     const ExperimentConfig& config,
                                     const std::vector<RunSpec>& runs,
                                     int jobs,
                                     const std::function<void(int, int)>& done = {});

/// CSV with a header row; numbers printed with 17 significant digits (exact round trip).
std::string recordsToCsv(const std::vector<RunRecord>& records);
/// Parses recordsToCsv output; throws InputError naming `source` on a malformed line.
std::vector<RunRecord> recordsFromCsv(const std::string& text, const std::string& source);
/// Sorted by index, duplicates (same index) rejected with InputError.
std::vector<RunRecord> mergeRecords(std::vector<std::vector<RunRecord>> parts,
                                    const std::string& source);

/// The Markdown report in the paper's layout (Tables 1–3, or the feasibility summary): ours as
/// mean ± sample variance, the paper's numbers beside them, Welch p-values of DEROA against
/// each other planner with significance (α = 0.05) marked, and a plain statement of where
/// DEROA does not come out ahead.
std::string experimentMarkdown(const ExperimentConfig& config,
                               const std::vector<RunRecord>& records);

}  // namespace deroa::planner
