// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "deroa/feedback/flight_history.hpp"
#include "deroa/geometry/layered_grid.hpp"

namespace deroa::feedback {

/// One update of a mission, as history/history.json lists it.
struct UpdateRecord {
  int index = 1;                     ///< 1 for the first update of a plan
  std::string from;                  ///< the mission folder it updated
  std::vector<std::string> flown;    ///< the track files, as given
  std::vector<std::string> reports;  ///< the report files, as given
  UpdateSummary summary;
};

/// The history an updated mission folder keeps under history/: history.json (the updates and
/// each UAV's state after the last), belief.tif (the map after everything flown and reported:
/// bands "belief" and "flown_looks"), and per update update-<k>/flown.geojson and
/// reports.geojson (what it applied, in WGS 84 with mission times).
struct MissionHistory {
  std::vector<UpdateRecord> updates;
  SearchState state;
  /// The update-<k>/ files of earlier updates (path inside the mission folder, bytes), copied
  /// as they are into the next folder.
  std::vector<std::pair<std::string, std::string>> earlier_files;
};

/// Reads the history of mission folder `dir` (whose grid is `spec`, its UAVs `uav_count`), or
/// nullopt when the folder has none (a plan that was never updated).
/// @throws InputError naming the file when history.json or belief.tif is damaged or does not
///         match the mission.
std::optional<MissionHistory> loadHistory(const std::filesystem::path& dir,
                                          const geometry::GridSpec& spec, int uav_count,
                                          const MissionClock& clock);

/// The files of history/ after `history` (with its latest update last): text files and the
/// belief raster, paths inside the mission folder.
std::vector<std::pair<std::string, std::string>> historyTextFiles(const MissionHistory& history,
                                                                  const std::string& crs_wkt,
                                                                  const MissionClock& clock);
geometry::LayeredGrid historyBelief(const MissionHistory& history);

/// history.json alone (its "format" is "deroa-history/1").
nlohmann::json historyJson(const MissionHistory& history);

}  // namespace deroa::feedback
