// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "deroa/planner/dmpc.hpp"
#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/mission_result.hpp"
#include "deroa/planner/mission_setup.hpp"

namespace deroa::planner {

/// The default planner `auto` (planner/README.md, "auto"): the mission planned with each
/// candidate planner, the plan of the highest score flown. Scores come from the prior and the
/// sensor model (P(T) and the time-discounted score D are expectations over the looks), never
/// from the simulated ground truth.

/// The candidates `auto` compares for `config`: DEROA, DEROA guided by the expanding square,
/// greedy, every search pattern and the lawnmower; DEROA alone when UAVs can fail (faults
/// scheduled or random), since it re-plans around a failure and a pattern does not re-split
/// its legs, and when every group of fleet.groups names its own planner (nothing is left to
/// choose).
std::vector<std::string> portfolioKinds(const MissionConfig& config);

/// DE generations of auto's DEROA candidates when planner.generations is left at its default:
/// their beam-search seed carries the plan (on the lost-person benchmark P and D moved within
/// their run-to-run spread from 6 to 24 generations), so the time goes to more candidates.
inline constexpr int kPortfolioGenerations = 6;

/// `config` planned by `kind`: planner.kind = kind; when `auto` compares several candidates,
/// for the DEROA ones the detection objective (pos, the probability the plans add, which
/// `auto` scores) when planner.objective is auto, and kPortfolioGenerations when
/// planner.generations is the default. With one candidate (faults) it is `deroa` as configured.
MissionConfig candidateConfig(const MissionConfig& config, const std::string& kind);

/// Missions `auto` holds in memory at once: two being planned and the best plan so far.
inline constexpr int kPortfolioMissionsInMemory = 3;

/// What `auto` maximizes: the mean of P(T) (Eq. 9 for static targets) and D.
double portfolioScore(const Metrics& metrics);

/// One mission planned by one planner (planMission for a single planner).
using PlanOne = std::function<MissionResult(const MissionSetup&, const ProgressCallback&)>;

/// Plans `setup` (planner.kind a portfolio) with each of portfolioKinds on two threads (this one
/// plans the first candidate with `progress`). Returns the plan of the
/// highest portfolioScore (ties: the earlier candidate) with the mission's own config, every
/// candidate's scores in MissionResult::portfolio and the whole run's wall time as
/// Timing::mission_ms. Deterministic given the config.
MissionResult planPortfolio(const MissionSetup& setup, const PlanOne& plan_one,
                            const ProgressCallback& progress);

}  // namespace deroa::planner
