// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "deroa/export/mission_export.hpp"
#include "deroa/feedback/mission_history.hpp"
#include "deroa/planner/mission_document.hpp"

namespace deroa::report {

/// A picture of the mission folder shown in the report.
struct ReportImage {
  std::string file;     ///< its name in the mission folder, e.g. "paths.png"
  std::string caption;  ///< one line under it
  std::string png;      ///< the file's bytes
};

/// Everything the report of a mission folder shows, read and checked.
struct MissionReport {
  std::filesystem::path source;   ///< the mission folder
  planner::MissionDocument plan;  ///< mission.json and map.json
  nlohmann::json metrics;         ///< metrics.json, all of it
  /// The mission as `deroa export` sees it (legs checked against the obstacles, flown
  /// altitudes over the elevation band); empty when the export refuses the mission.
  std::optional<exporter::ExportMission> exported;
  std::string export_problem;  ///< why `exported` is empty: the export's message
  std::optional<feedback::MissionHistory> history;  ///< history/ of an updated mission
  std::string crs_name;                             ///< "WGS 84 / UTM zone 31N (EPSG:32631)"
  /// The bundle's manifest.json when the bundle map.json names can be found from the current
  /// folder (its identity: config, hashes, bands); null otherwise, `bundle_note` says why.
  nlohmann::json bundle_manifest;
  std::string bundle_note;
  std::vector<ReportImage> images;            ///< the pictures found, in report order
  std::vector<std::string> missing_images;    ///< the optional pictures the folder lacks
  std::vector<std::filesystem::path> inputs;  ///< every file read, so no output replaces one
};

/// Reads mission folder `dir` for its report: mission.json, map.json and metrics.json (all
/// required), the pictures (paths.png, posterior.png, plot-coverage.png,
/// plot-high-prob-coverage.png, plot-detection.png: each when present), history/ when present,
/// the export's checks of every leg, and the map bundle's manifest when it can be found.
/// @throws InputError naming the folder or file when the folder is missing, is not a mission
///         folder (no mission.json) or one of its JSON files is missing, unreadable or damaged.
MissionReport loadMissionReport(const std::filesystem::path& dir);

/// The report as one self-contained HTML page (README "Mission reports"): scenario, pictures
/// (inline `data:image/png;base64,` URIs), one row per UAV, every metric beside its bound, the
/// history of updates; printable on A4 landscape, no script, no external resource. The same
/// folder gives the same bytes.
std::string reportHtml(const MissionReport& report);

}  // namespace deroa::report
