// SPDX-License-Identifier: MIT
// deroa experiment (arrives with its issue).
#include "cli.hpp"

namespace deroa::cli {
void addExperimentCommand(CLI::App&, Dispatch&) {}
}  // namespace deroa::cli
