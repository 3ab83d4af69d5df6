// SPDX-License-Identifier: MIT
// Inside the export library only.
#pragma once

#include <cstddef>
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

/// Who flies a leg, for messages: "UAV 3", or "UAV 3, sortie 2" (0-based `sortie`) in a mission
/// of sorties.
std::string flightName(const ExportMission& m, const ExportUav& u, std::size_t sortie);

/// How the exported altitudes were chosen, one line for stdout.
std::string altitudeSummary(const ExportMission& m);

}  // namespace deroa::exporter::detail
