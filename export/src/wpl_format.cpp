// SPDX-License-Identifier: MIT
// QGC WPL 110 (MAVLink waypoint text), one per UAV (per sortie with fleet.return_to_base).
#include <array>
#include <cmath>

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

std::string wplFile(const ExportMission& m, const ExportUav& u, const ExportSortie& f,
                    const ExportOptions& o) {
  const ExportWaypoint& home = u.waypoints[f.begin];
  std::string s = "QGC WPL 110\n";
  int i = 0;
  // Row 0 is home, always AMSL; 0 when the take-off altitude is unknown.
  s += wplLine(i++, true, kFrameGlobal, kCmdNavWaypoint, {0, 0, 0, 0}, home.lon_lat.y(),
               home.lon_lat.x(), u.home_amsl_m.value_or(0.0));
  const int frame = autopilotFrame(o);
  for (const AutopilotItem& it : autopilotItems(m, u, f, o)) {
    std::array<double, 4> p = it.params;
    // Plain text has no null: an unset yaw (param 4) is 0, which autopilots ignore for fixed
    // wings.
    for (double& v : p) v = std::isnan(v) ? 0.0 : v;
    s += wplLine(i++, false, frame, it.command, p, it.lat, it.lon, it.altitude);
  }
  return s;
}

}  // namespace deroa::exporter::detail
