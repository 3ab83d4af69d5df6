// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "deroa/export/mission_export.hpp"
#include "deroa/planner/mission_document.hpp"

namespace deroa::exporter {

enum class ExportFormat { Plan, Wpl, Kml, GeoJson, Gpx, Csv };

/// "plan", "wpl", ... (the --format values), in ExportFormat order.
const std::vector<std::string>& exportFormatNames();
ExportFormat exportFormatFromName(const std::string& name);  ///< throws std::out_of_range

/// One output file: name inside the output folder and its bytes.
struct ExportFile {
  std::string name;
  std::string text;
};

/// Renders one format: one file per UAV for plan (uav-<id>.plan) and wpl (uav-<id>.waypoints),
/// per sortie with fleet.return_to_base (uav-<id>-sortie-<k>.plan, k from 1); one file for the
/// whole fleet otherwise (mission.kml, mission.geojson, mission.gpx, mission.csv). Nothing
/// touches the disk.
/// @throws InputError for plan and wpl when an altitude in options.altitude_frame is unknown
///         (no DEM value and no --home-alt-m), naming the UAV and the option to give.
std::vector<ExportFile> renderFormat(const ExportMission& mission, ExportFormat format,
                                     const ExportOptions& options);

/// Writes all files into `dir` (created if missing) or none: every file goes to a temporary
/// sibling first, and only when all are complete are they renamed into place.
/// @throws InputError naming `dir` when it cannot be created or written.
void writeAllOrNothing(const std::filesystem::path& dir, const std::vector<ExportFile>& files);

/// What `deroa plan` writes by default besides its own outputs: mission.geojson and the .plan
/// files (one per UAV, or per sortie), or what of them can be made plus a one-line reason (no
/// CRS, a leg crossing an obstacle, .plan altitudes unknown).
struct DefaultExports {
  std::vector<ExportFile> files;
  std::string problem;  ///< empty when `files` holds every default export
};
DefaultExports defaultPlanExports(const planner::MissionDocument& doc);

}  // namespace deroa::exporter
