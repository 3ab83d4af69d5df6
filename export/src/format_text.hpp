// SPDX-License-Identifier: MIT
// What the format writers share (inside the export library only).
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "deroa/export/mission_export.hpp"
#include "deroa/geometry/markup.hpp"

namespace deroa::exporter::detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr int kDegreeDecimals = 9;  // 1e-9 deg ≈ 0.1 mm: far below the 1e-7 deg asked for

// MAVLink numbers (common.xml).
inline constexpr int kCmdNavWaypoint = 16;
inline constexpr int kCmdNavReturnToLaunch = 20;
inline constexpr int kCmdNavLand = 21;
inline constexpr int kCmdNavTakeoff = 22;
inline constexpr int kCmdDoLandStart = 189;  // marks where a fixed wing's landing sequence starts
inline constexpr int kFrameGlobal = 0;       // MAV_FRAME_GLOBAL: altitude AMSL
inline constexpr int kFrameGlobalRelativeAlt = 3;  // MAV_FRAME_GLOBAL_RELATIVE_ALT: above home
inline constexpr int kAutopilotArduPilot = 3;      // MAV_AUTOPILOT_ARDUPILOTMEGA
inline constexpr int kAutopilotPx4 = 12;           // MAV_AUTOPILOT_PX4
inline constexpr int kTypeFixedWing = 1;           // MAV_TYPE_FIXED_WING
inline constexpr int kTypeQuadrotor = 2;           // MAV_TYPE_QUADROTOR
inline constexpr double kFixedWingTakeoffPitchDeg = 15.0;  // QGC's default minimum take-off pitch
inline constexpr int kQgcFenceActionHold = 2;              // QGCFencePolygon's default fenceAction

/// Fixed-point text without locale (geometry::formatFixed); 9 decimals of a degree, mm.
std::string deg(double v);
std::string metres(double v);

/// A number for JSON rounded to `decimals` (nlohmann prints the shortest exact form of that).
double rounded(double v, int decimals);

using geometry::xmlEscape;  // KML, GPX
std::string csvField(const std::string& s);

/// The UAV's colour (palette.hpp) as KML's aabbggrr and as #rrggbb (GeoJSON "stroke").
std::string kmlColor(int id);
std::string webColor(int id);

/// The same for the same mission wherever its folder is, so identical runs export identically.
std::string title(const ExportMission& m);

/// A LineString needs two positions; a UAV that never left its start repeats it.
std::vector<ExportWaypoint> linePoints(const ExportUav& u);
/// The same for one sortie of it.
std::vector<ExportWaypoint> linePoints(const ExportUav& u, const ExportSortie& f);

/// The group of UAV `u`; only for a mission with groups.
const planner::GroupSummary& groupOf(const ExportMission& m, const ExportUav& u);

/// Half a cell [m]: a waypoint is reached within it.
double acceptanceRadiusM(const ExportMission& m);

/// The altitude an autopilot file gives for a waypoint, in the frame of the options (known
/// there: requireAutopilotAltitudes refuses the export otherwise), and that frame's MAVLink id.
double autopilotAltitude(const ExportWaypoint& w, const ExportOptions& o);
int autopilotFrame(const ExportOptions& o);

/// Autopilot files need every altitude in their frame, and a landing in AMSL that of home.
/// @throws InputError naming mission.json, the UAV and the option that would give it.
void requireAutopilotAltitudes(const ExportMission& m, const ExportOptions& o);

/// One MAVLink mission item of an autopilot file, before the format's rounding and syntax.
struct AutopilotItem {
  int command = 0;
  std::array<double, 4> params{};  ///< param 1 to 4; NaN = not given (yaw)
  double lat = 0.0;                ///< [deg]; 0 without a position
  double lon = 0.0;                ///< [deg]; 0 without a position
  double altitude = 0.0;           ///< [m] in the options' frame; 0 without a position
  bool has_position = true;        ///< false for RTL
};

/// What sortie `f` of UAV `u` flies: the take-off (unless re-planned in the air), its waypoints,
/// then the landing at its last waypoint when it comes home — NAV_LAND, after DO_LAND_START for
/// a fixed wing —, else RTL.
std::vector<AutopilotItem> autopilotItems(const ExportMission& m, const ExportUav& u,
                                          const ExportSortie& f, const ExportOptions& o);

/// True when every waypoint of every UAV has an altitude above mean sea level.
bool allAmslKnown(const ExportMission& m);

/// The planned altitude and its reference: the fleet's (per group with groups), or UAV `u`'s.
std::string plannedAltitudeText(const ExportMission& m);
std::string plannedAltitudeText(const ExportMission& m, const ExportUav& u);
nlohmann::json optionalJson(const std::optional<double>& v);

/// One writer per format; the autopilot files are per sortie.
std::string planFile(const ExportMission& m, const ExportUav& u, const ExportSortie& f,
                     const ExportOptions& o);
std::string wplFile(const ExportMission& m, const ExportUav& u, const ExportSortie& f,
                    const ExportOptions& o);
std::string geoJsonFile(const ExportMission& m);
std::string kmlFile(const ExportMission& m);
std::string gpxFile(const ExportMission& m);
std::string csvFile(const ExportMission& m);

}  // namespace deroa::exporter::detail
