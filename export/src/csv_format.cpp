// SPDX-License-Identifier: MIT
// CSV, one row per waypoint.
#include "deroa/geometry/format.hpp"

#include "format_text.hpp"

namespace deroa::exporter::detail {

using nlohmann::json;

std::string csvFile(const ExportMission& m) {
  auto cell = [](const std::optional<double>& v) { return v ? metres(*v) : std::string(); };
  std::string s = "uav,seq,time_s,x,y,lat,lon,alt_amsl_m,alt_above_home_m,ground_m\n";
  for (const ExportUav& u : m.uavs) {
    for (std::size_t k = 0; k < u.waypoints.size(); ++k) {
      const ExportWaypoint& w = u.waypoints[k];
      s += csvField(std::to_string(u.id)) + "," + std::to_string(k) + "," +
           geometry::formatFixed(w.time_s, 3) + "," + metres(w.xy.x()) + "," + metres(w.xy.y()) +
           "," + deg(w.lon_lat.y()) + "," + deg(w.lon_lat.x()) + "," + cell(w.altitude_amsl_m) +
           "," + cell(w.altitude_above_home_m) + "," + cell(w.ground_m) + "\n";
    }
  }
  return s;
}

}  // namespace deroa::exporter::detail
