// SPDX-License-Identifier: MIT
// deroa plan (arrives with the planner).
#include "cli.hpp"

namespace deroa::cli {
void addPlanCommand(CLI::App&, Dispatch&) {}
}  // namespace deroa::cli
