// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "deroa/planner/turn_planner.hpp"

namespace deroa::planner {

/// One planner of deroa (planner/README.md, "Planners"). What names, titles, colours or makes
/// a planner comes from its entry, so adding one is its own file and one line of the registry.
struct PlannerEntry {
  std::string name;          ///< planner.kind, --planner, runs.csv: "deroa", "pso", ...
  std::string title;         ///< summaries, tables, plot legends: "DEROA", "PSO", "GS", ...
  std::uint32_t colour = 0;  ///< in plots, 0xRRGGBB
  /// Plans inside the cooperative allocation (allocation.hpp): its reward gains S5.
  bool cooperative = false;
  std::function<std::unique_ptr<TurnPlanner>(const PlannerSetup&)> make;
  /// metrics.json "planner": reward evaluations per UAV per planning cycle, and why.
  std::function<nlohmann::json(const MissionConfig&)> budget;
  /// The planner's own parameters as scenario keys of mission.json and metrics.json.
  std::function<nlohmann::json(const MissionConfig&)> settings;
  /// Not a per-UAV planner but the portfolio of other planners (`auto`, portfolio.hpp): planMission
  /// plans with each and keeps the best; `make` is never called.
  bool portfolio = false;
};

/// Every planner, the default first.
const std::vector<PlannerEntry>& plannerRegistry();

/// The name mission.yaml's planner.kind defaults to.
const std::string& defaultPlannerName();

/// The entry named `name`, or nullptr.
const PlannerEntry* findPlanner(const std::string& name);

/// The entry named `name`. @throws std::out_of_range naming it (configs are validated, so this
/// is a programming error).
const PlannerEntry& plannerEntry(const std::string& name);

/// The registry's names in order, e.g. for messages: "deroa, pso, greedy, lawnmower".
std::vector<std::string> plannerNames();
std::string plannerNameList();

}  // namespace deroa::planner
