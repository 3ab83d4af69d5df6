// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "deroa/planner/dmpc.hpp"
#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/mission_result.hpp"

namespace deroa::planner {

/// Plans a whole mission with the planner of config.planner.kind inside the shared DMPC loop,
/// against the simulated ground truth (SimulatedSearch). Deterministic given config.seed: the
/// same inputs give a byte-identical missionToJson dump.
MissionResult planMission(const MissionSetup& setup, const ProgressCallback& progress = {});

/// The same for a config built in code: setUpMission (source config.source, or "mission"),
/// then planMission.
MissionResult planMission(const PlanningMap& map,
                          const MissionConfig& config,
                          const ProgressCallback& progress = {});

/// mission.json: grid, per UAV status, failure time, track (cells, headings, times, world x,y),
/// simplified waypoints, turn counts, path length; ground-truth targets. No wall-clock times.
nlohmann::json missionToJson(const MissionResult& result, const geometry::GridSpec& spec);

/// metrics.json: every metric with its bound, the scenario and the timings.
nlohmann::json metricsToJson(const MissionResult& result);

/// The planner's name and its reward-evaluation budget (metrics.json "planner").
nlohmann::json plannerJson(const MissionConfig& config);

/// A one-screen plain-text summary: each metric named precisely, bounds beside them.
std::string summaryText(const MissionResult& result);

}  // namespace deroa::planner
