// SPDX-License-Identifier: MIT
// The paper's section-4 experiments, and the scaling sweep, as independent, seeded runs
// (OMPL-benchmark style): experiment.yaml, the run list, shards of it and a parallel runner. The
// records of the runs are run_records.hpp's, the tables experiment_report.hpp's.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/mission_result.hpp"
#include "deroa/planner/run_records.hpp"

namespace deroa::planner {

/// The paper's four experiments (section 4) and ours over fleet size, time and bases.
enum class ExperimentKind { Feasibility, Robustness, Quality, Runtime, Scaling };

/// The planner the experiments' tables compare the others with (p-values, "where DEROA does
/// not come out ahead") and the feasibility figures draw: the paper's method as `deroa` plans it.
inline const std::string kReferencePlanner = "deroa";

const char* experimentKindName(ExperimentKind kind);
std::optional<ExperimentKind> parseExperimentKind(const std::string& name);

/// One experiment, resolved: which planners, fleet sizes, mission times and bases, how many runs.
struct ExperimentConfig {
  ExperimentKind kind = ExperimentKind::Robustness;
  MissionConfig mission;               ///< the base scenario (experiment.yaml `mission:`)
  std::filesystem::path mission_path;  ///< where it was read from
  std::uint64_t base_seed = 1000;      ///< run r uses seed base_seed + r (same for all planners)
  std::vector<std::string> planners;   ///< names of plannerRegistry()
  std::vector<int> fleet_sizes;        ///< one entry except for feasibility and scaling
  std::vector<double> times_min;       ///< mission times [min]
  /// Take-off bases (RunSpec::bases): 1 = the mission's own, k > 1 = k spread over the map.
  /// Only scaling varies it; the other experiments fly {1}.
  std::vector<int> bases = {1};
  int runs = 25;
  std::optional<double> fault_rate_per_hour;  ///< random faults instead of the mission's faults
  /// Where list entries were read, "file:line:col" by key path ("scaling.fleet_sizes[3]"), for
  /// checks that need the map (checkExperimentMissions); empty for configs built in code.
  std::map<std::string, std::string> positions;
};

/// Reads experiment.yaml (schema in planner/README.md) for one experiment; strict like
/// mission.yaml (unknown keys are errors). `mission:` is a path relative to the YAML file. The
/// experiment is `kind`, or, when empty, the file's `kind:` key (a resolved file names it);
/// both given and different is an error.
ExperimentConfig loadExperimentConfig(const std::filesystem::path& yaml,
                                      std::optional<ExperimentKind> kind);

/// The experiment exactly as it ran (after command-line overrides), as YAML that
/// loadExperimentConfig reads back: its `kind:`, `mission: mission.yaml` (the copy beside it),
/// the seeds, planners, and its section.
std::string resolvedExperimentYaml(const ExperimentConfig& config);

/// The loader's value checks, for a config changed after loading (command-line overrides such
/// as --runs, --times, --fleet-sizes and --bases): runs ≥ 1; planners, fleet sizes, times and
/// bases non-empty and without repeats; fleet sizes and bases ≥ 1, bases other than {1} only
/// for scaling; every time > 0 and within the mission's endurance; a fault rate > 0 and
/// finite. Throws InputError naming `source` and the field. (loadExperimentConfig already
/// applies them with file positions.)
void validateExperimentConfig(const ExperimentConfig& config, const std::string& source);

/// All runs in a fixed order: fleet size, mission time, bases, run, planner (innermost). With
/// one entry of bases (every experiment but scaling) that is fleet size, time, run, planner.
std::vector<RunSpec> experimentRuns(const ExperimentConfig& config);

/// The deterministic slice i of n (0-based i < n): runs with index % n == i.
std::vector<RunSpec> shardRuns(const std::vector<RunSpec>& runs, int shard, int shard_count);

/// The mission of one run: base scenario, planner, fleet size, time, seed, faults, bases
/// (bases > 1: `fleet.bases: k` instead of the mission's bases or starts).
MissionConfig runMission(const ExperimentConfig& config, const RunSpec& run);

/// Sets up the mission of every (fleet size, bases) at the longest time on `map` before any
/// run, with the memory of `parallel_runs` missions at once: a fleet the map cannot place, a
/// bad scenario or a memory budget exceeded fails before hours of runs. The InputError names
/// the fleet-size entry of experiment.yaml ("file:line:col: key 'scaling.fleet_sizes[3]' = 100
/// (4 bases, 300 min): <the mission's error>").
void checkExperimentMissions(const ExperimentConfig& config, const PlanningMap& map,
                             int parallel_runs);

/// Runs `runs` on `jobs` threads (≥ 1). Records come back in the order of `runs` whatever
/// `jobs` is, and each run depends only on its own seed, so results do not depend on `jobs`
/// (except wall_s). `done(k, n)` is called after each run, serialized (under a lock), possibly
/// from a worker thread.
std::vector<RunRecord> runExperiment(const PlanningMap& map, const ExperimentConfig& config,
                                     const std::vector<RunSpec>& runs, int jobs,
                                     const std::function<void(int, int)>& done = {});

}  // namespace deroa::planner
