// SPDX-License-Identifier: MIT
#pragma once

#include <limits>
#include <vector>

#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/rng.hpp"

namespace deroa::planner {

/// Failure time of each UAV [s] (index = id − 1), +inf for none.
/// - none: all +inf;
/// - scheduled: the listed times (the earliest if a UAV is listed twice);
/// - random: exponential with rate λ = rate_per_hour/3600 per UAV, t = −ln(1 − u)/λ from the
///   given rng (u = uniform01), kept only when t < duration_s.
std::vector<double> failureTimes(const MissionConfig& config, double duration_s, Rng& rng);

}  // namespace deroa::planner
