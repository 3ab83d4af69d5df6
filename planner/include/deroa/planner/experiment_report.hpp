// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "deroa/planner/experiment.hpp"
#include "deroa/planner/run_records.hpp"

namespace deroa::planner {

/// The Markdown report in the paper's layout (Tables 1–3, or the feasibility summary): ours as
/// mean ± sample variance, the paper's numbers beside them, Welch p-values of DEROA against
/// each other planner with significance (α = 0.05) marked, and a plain statement of where
/// DEROA does not come out ahead.
std::string experimentMarkdown(const ExperimentConfig& config,
                               const std::vector<RunRecord>& records);

}  // namespace deroa::planner
