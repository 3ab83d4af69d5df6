// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "deroa/geometry/layered_grid.hpp"
#include "deroa/geometry/terrain.hpp"
#include "deroa/planner/mission_result.hpp"

#include "cli.hpp"
#include "render_paths.hpp"

namespace deroa::cli {

/// What `deroa plan` and `deroa update` write into a mission folder.
struct MissionFolder {
  std::string out;           ///< the folder (--out)
  std::string bundle;        ///< the map bundle the mission was planned on, as given
  std::string mission_yaml;  ///< the mission.yaml text it was planned from (kept as mission.yaml)
  std::string title;         ///< of paths.png
  VisibilityView view;
  /// More files (path inside the folder, bytes), e.g. the history of an updated mission.
  std::vector<std::pair<std::string, std::string>> extra_files;
  /// More GeoTIFFs (path inside the folder, bands).
  std::vector<std::pair<std::string, geometry::LayeredGrid>> extra_rasters;
  /// Print nothing (deroa update --follow prints JSON lines): the warnings are returned instead.
  bool quiet = false;
};

/// Writes the folder whole or not at all: mission.yaml, mission.json, map.json, metrics.json,
/// paths.png, posterior.tif, the default exports (mission.geojson, uav-<id>.plan or
/// uav-<id>-sortie-<k>.plan) and the extras; then prints the summary, terrain clearance and
/// what was written — or, when quiet, returns the warnings (one per line) and prints nothing.
std::string writeMissionFolder(const MissionFolder& folder, const planner::MissionResult& result,
                               const planner::PlanningMap& map,
                               const geometry::TerrainModel* terrain);

}  // namespace deroa::cli
