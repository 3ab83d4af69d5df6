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
/// same inputs give a byte-identical mission.json.
MissionResult planMission(const MissionSetup& setup, const ProgressCallback& progress = {});

/// The same for a config built in code: setUpMission (source config.source, or "mission"),
/// then planMission.
MissionResult planMission(const PlanningMap& map, const MissionConfig& config,
                          const ProgressCallback& progress = {});

/// The scenario of a mission (fleet, sensor, mission, planner settings, seed) as mission.json
/// and metrics.json hold it; metrics.json always names the planner (`always_name_planner`),
/// mission.json only when it is not the default one.
nlohmann::json scenarioJson(const MissionResult& result, bool always_name_planner);

/// metrics.json: every metric with its bound, the scenario and the timings.
nlohmann::json metricsToJson(const MissionResult& result);

/// The planner's name and its reward-evaluation budget (metrics.json "planner").
nlohmann::json plannerJson(const MissionConfig& config);

/// A one-screen plain-text summary: each metric named precisely, bounds beside them.
std::string summaryText(const MissionResult& result);

}  // namespace deroa::planner
