// SPDX-License-Identifier: MIT
// The record of one experiment run and its CSV form (runs.csv).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "deroa/planner/mission_result.hpp"

namespace deroa::planner {

/// One run of an experiment.
struct RunSpec {
  int index = 0;        ///< position in the full run list
  std::string planner;  ///< a name of plannerRegistry()
  int uav_count = 0;
  double time_min = 0.0;
  int run = 0;  ///< 0 .. runs − 1
  std::uint64_t seed = 0;
  /// Where the fleet takes off: 1 = the mission's own base(s) (fleet.base_xy, fleet.bases or
  /// the map centre), k > 1 = `fleet.bases: k`, k bases spread over the map.
  int bases = 1;
};

/// What one run measured (a CSV row).
struct RunRecord {
  RunSpec spec;
  double coverage = 0.0;
  double coverage_working = 0.0;
  double high_prob_coverage = 0.0;
  double high_prob_coverage_working = 0.0;
  double discovery_probability = 0.0;
  double discovery_probability_working = 0.0;
  /// Metrics::coverage_bound: the most these tracks could cover.
  double coverage_swath_bound = 0.0;
  /// Metrics::discovery_bound: prior mass of that many best cells.
  double discovery_best_cells_bound = 0.0;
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

/// CSV with a header row; numbers printed with 17 significant digits (exact round trip). The
/// columns: index, planner, uav_count, mission_min, run, seed, the metrics, wall_s, bases.
std::string recordsToCsv(const std::vector<RunRecord>& records);
/// Parses recordsToCsv output; throws InputError naming `source` on a malformed line. Files
/// written before the `bases` column existed (the same header without it) read with bases 1.
std::vector<RunRecord> recordsFromCsv(const std::string& text, const std::string& source);
/// Sorted by index, duplicates (same index) rejected with InputError.
std::vector<RunRecord> mergeRecords(std::vector<std::vector<RunRecord>> parts,
                                    const std::string& source);

}  // namespace deroa::planner
