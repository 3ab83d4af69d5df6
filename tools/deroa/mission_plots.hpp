// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "deroa/planner/mission_result.hpp"

namespace deroa::cli {

/// The plots of one mission over its time, each metric beside its bound (dashed):
/// plot-coverage.png (Eq. 8 and the swath bound), plot-high-prob-coverage.png (and its swath
/// bound), plot-detection.png (POS / P(t) and the best-cells bound). (file name, PNG bytes).
std::vector<std::pair<std::string, std::vector<unsigned char>>> missionPlots(
    const planner::MissionResult& result);

}  // namespace deroa::cli
