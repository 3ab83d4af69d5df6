// SPDX-License-Identifier: MIT
// What the format writers share (inside the export library only).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "deroa/export/mission_export.hpp"

namespace deroa::exporter::detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr int kDegreeDecimals = 9;  // 1e-9 deg ≈ 0.1 mm: far below the 1e-7 deg asked for

// MAVLink numbers (common.xml).
inline constexpr int kCmdNavWaypoint = 16;
inline constexpr int kCmdNavReturnToLaunch = 20;
inline constexpr int kCmdNavTakeoff = 22;
inline constexpr int kFrameGlobal = 0;             // MAV_FRAME_GLOBAL: altitude AMSL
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

std::string xmlEscape(const std::string& s);
std::string csvField(const std::string& s);

/// The UAV's colour (palette.hpp) as KML's aabbggrr and as #rrggbb (GeoJSON "stroke").
std::string kmlColor(int id);
std::string webColor(int id);

/// The same for the same mission wherever its folder is, so identical runs export identically.
std::string title(const ExportMission& m);

/// A LineString needs two positions; a UAV that never left its start repeats it.
std::vector<ExportWaypoint> linePoints(const ExportUav& u);

/// Half a cell [m]: a waypoint is reached within it.
double acceptanceRadiusM(const ExportMission& m);

/// The altitude an autopilot file gives for a waypoint, in the frame of the options (known
/// there: requireAutopilotAltitudes refuses the export otherwise), and that frame's MAVLink id.
double autopilotAltitude(const ExportWaypoint& w, const ExportOptions& o);
int autopilotFrame(const ExportOptions& o);

/// Autopilot files need every altitude in their frame.
/// @throws InputError naming mission.json, the UAV and the option that would give it.
void requireAutopilotAltitudes(const ExportMission& m, const ExportOptions& o);

/// True when every waypoint of every UAV has an altitude above mean sea level.
bool allAmslKnown(const ExportMission& m);

std::string plannedAltitudeText(const ExportMission& m);
nlohmann::json optionalJson(const std::optional<double>& v);

/// One writer per format.
std::string planFile(const ExportMission& m, const ExportUav& u, const ExportOptions& o);
std::string wplFile(const ExportMission& m, const ExportUav& u, const ExportOptions& o);
std::string geoJsonFile(const ExportMission& m);
std::string kmlFile(const ExportMission& m);
std::string gpxFile(const ExportMission& m);
std::string csvFile(const ExportMission& m);

}  // namespace deroa::exporter::detail
