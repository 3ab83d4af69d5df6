// SPDX-License-Identifier: MIT
// deroa export (arrives with its issue).
#include "cli.hpp"

namespace deroa::cli {
void addExportCommand(CLI::App&, Dispatch&) {}
}  // namespace deroa::cli
