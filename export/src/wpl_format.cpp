// SPDX-License-Identifier: MIT
// QGC WPL 110 (MAVLink waypoint text), one per UAV.
#include <array>

#include "deroa/geometry/format.hpp"

#include "format_text.hpp"

namespace deroa::exporter::detail {

using nlohmann::json;

namespace {

std::string wplLine(int index, bool current, int frame, int command, const std::array<double, 4>& p,
                    double lat, double lon, double alt) {
  std::string s = std::to_string(index) + "\t" + (current ? "1" : "0") + "\t" +
                  std::to_string(frame) + "\t" + std::to_string(command);
  for (const double v : p) s += "\t" + geometry::formatFixed(v, 6);
  s += "\t" + deg(lat) + "\t" + deg(lon) + "\t" + metres(alt) + "\t1\n";
  return s;
}

}  // namespace

std::string wplFile(const ExportMission& m, const ExportUav& u, const ExportOptions& o) {
  const double lat0 = u.waypoints.front().lon_lat.y();
  const double lon0 = u.waypoints.front().lon_lat.x();
  const double pitch = o.vehicle == VehicleKind::FixedWing ? kFixedWingTakeoffPitchDeg : 0.0;
  // Plain text has no null: yaw (param 4) is 0, which autopilots ignore for fixed wings.
  std::string s = "QGC WPL 110\n";
  int i = 0;
  const int frame = autopilotFrame(o);
  // Row 0 is home, always AMSL; 0 when the take-off altitude is unknown.
  s += wplLine(i++, true, kFrameGlobal, kCmdNavWaypoint, {0, 0, 0, 0}, lat0, lon0,
               u.home_amsl_m.value_or(0.0));
  if (!u.airborne_start) {  // a UAV re-planned in the air flies on from where it is
    s += wplLine(i++, false, frame, kCmdNavTakeoff, {pitch, 0, 0, 0}, lat0, lon0,
                 autopilotAltitude(u.waypoints.front(), o));
  }
  for (const ExportWaypoint& w : u.waypoints) {
    s += wplLine(i++, false, frame, kCmdNavWaypoint, {0, acceptanceRadiusM(m), 0, 0}, w.lon_lat.y(),
                 w.lon_lat.x(), autopilotAltitude(w, o));
  }
  s += wplLine(i++, false, frame, kCmdNavReturnToLaunch, {0, 0, 0, 0}, 0, 0, 0);
  return s;
}

}  // namespace deroa::exporter::detail
