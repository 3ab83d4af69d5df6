// SPDX-License-Identifier: MIT
// Inside the export library only.
#pragma once

#include <string>

#include "deroa/export/mission_export.hpp"

namespace deroa::exporter::detail {

/// The altitudes UAV `u` flies and its heights above the ground crossed (prepareExport's rule).
/// Leaves an altitude empty when it cannot be known: the autopilot writers refuse those, the
/// others leave them out.
/// @throws InputError naming `mission_file`, the UAV and the leg when a leg passes below the
///         ground it crosses.
void resolveAltitudes(const ExportMission& m, ExportUav& u, const ExportOptions& options,
                      const std::string& mission_file);

/// How the exported altitudes were chosen, one line for stdout.
std::string altitudeSummary(const ExportMission& m);

}  // namespace deroa::exporter::detail
