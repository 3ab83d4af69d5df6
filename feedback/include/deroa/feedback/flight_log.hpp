// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deroa/geometry/polygon.hpp"

namespace deroa::feedback {

/// Turns the times of a flight log into mission time [s from the mission start].
struct MissionClock {
  /// mission.start_time as Unix time [s, UTC]; empty when the mission has none, and then only
  /// mission times (time_s) can be read, never ISO 8601 times.
  std::optional<double> start_unix_s;
};

/// One vertex of a flown track.
struct FlownPoint {
  double time_s = 0.0;                ///< mission time [s]
  Eigen::Vector2d xy{0.0, 0.0};       ///< [m, map CRS]
  Eigen::Vector2d lon_lat{0.0, 0.0};  ///< [deg, WGS 84] as read
};

/// What one UAV flew, in time order.
struct FlownTrack {
  int uav = 1;                     ///< 1-based UAV id
  std::vector<FlownPoint> points;  ///< at least one
  std::string source;              ///< names file and track in messages, e.g. "f.gpx: track 2"
};

/// Reads flown tracks in WGS 84 with a time per vertex; the format follows the extension:
/// - `.gpx`: GPX 1.1, one `<trk>` per UAV named "UAV <id>" (as `deroa export` writes) or
///   "<id>", `<trkpt>` with `<time>` (ISO 8601);
/// - `.geojson` / `.json`: a FeatureCollection of LineString features (as `deroa export`
///   writes) with `properties.uav` and a time per vertex, `properties.times_s` [mission s] or
///   `properties.coordTimes` [ISO 8601];
/// - `.csv`: a header naming `uav`, `lat`, `lon` and `time_s` or `time` (ISO 8601), one row
///   per vertex (the layout of `deroa export --format csv`; other columns are ignored).
/// Positions are converted to the map CRS (`crs_wkt`) with PROJ. Several tracks of one UAV in
/// a file are returned as they come (the caller merges).
/// @throws InputError naming the file and the track or row: unknown extension, unreadable or
///         empty (no track), a track without a UAV id, a vertex without a time or with one that
///         does not parse, ISO times while the mission has no start time, times before the
///         mission start or going backwards, latitudes or longitudes out of range.
std::vector<FlownTrack> readFlownTracks(const std::filesystem::path& file,
                                        const std::string& crs_wkt, const MissionClock& clock);

/// What a report says.
enum class ReportKind {
  Detection,  ///< the target seen at a point (or in an area)
  Clue,       ///< a sign of the target (found object, track) at a point or in an area
  Searched,   ///< an area searched by others, with its probability of detection p_d
  Lost,       ///< a UAV lost (crashed, link lost for good) at `time_s`
  Landed,     ///< a UAV landed early at `time_s`
};
const char* reportKindName(ReportKind kind);  ///< "detection", "clue", …

/// One report, positions in the map CRS.
struct Report {
  ReportKind kind = ReportKind::Detection;
  double time_s = 0.0;                   ///< mission time [s]
  std::optional<int> uav;                ///< the reporting UAV (required for lost / landed), or
  std::string team;                      ///< a ground team's name (when not a UAV)
  std::optional<Eigen::Vector2d> point;  ///< [m, map CRS]
  std::optional<Eigen::Vector2d> point_lon_lat;
  std::vector<geometry::Polygon> area;  ///< [m, map CRS]; polygons for areas
  double radius_m = 0.0;      ///< around `point` (clue, searched); 0 = the cell of the point
  double confidence = 1.0;    ///< (0, 1]: the probability that the report is genuine
  std::optional<double> p_d;  ///< searched: the searchers' probability of detection (0, 1]
  std::string source;         ///< names file and feature / row in messages
};

/// Reads reports from GeoJSON (`.geojson` / `.json`: Point, Polygon or MultiPolygon features,
/// or no geometry for lost / landed) or CSV (`.csv`: lat/lon columns for a point, a `wkt`
/// column in lon/lat for an area), with the properties or columns
/// `kind`, `time_s` or `time` (ISO 8601), `uav` or `team`, `confidence` (default 1),
/// `radius_m` (default 0), `p_d` (searched). A file with a header or a FeatureCollection but no
/// report gives none.
/// @throws InputError naming the file, feature or row and the key: unknown extension, an empty
///         or unreadable file, an unknown kind, no time, neither uav nor team, lost / landed
///         without a uav, a detection or clue without a position, searched without an area (a
///         polygon, or a point with radius_m > 0) or without p_d in (0, 1], confidence outside
///         (0, 1], radius_m < 0, times before the mission start, ISO times without a mission
///         start time, invalid polygons.
std::vector<Report> readReports(const std::filesystem::path& file, const std::string& crs_wkt,
                                const MissionClock& clock);

/// The GeoJSON layouts the readers read (what `deroa fly` writes and the history keeps):
/// tracks as LineStrings with properties uav, times_s (and coordTimes when the clock has a
/// start); reports as features with the properties above (and time when the clock has a
/// start). Coordinates from lon_lat / point_lon_lat, areas converted from `crs_wkt`.
std::string flownTracksGeoJson(const std::vector<FlownTrack>& tracks, const MissionClock& clock);
std::string reportsGeoJson(const std::vector<Report>& reports, const std::string& crs_wkt,
                           const MissionClock& clock);

}  // namespace deroa::feedback
