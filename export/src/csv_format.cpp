// SPDX-License-Identifier: MIT
// CSV, one row per waypoint.
#include "deroa/geometry/format.hpp"

#include "format_text.hpp"

namespace deroa::exporter::detail {

using nlohmann::json;

std::string csvFile(const ExportMission& m) {
  auto cell = [](const std::optional<double>& v) { return v ? metres(*v) : std::string(); };
  const bool groups = !m.groups.empty();
  std::string s = "uav,seq,time_s,x,y,lat,lon,alt_amsl_m,alt_above_home_m,ground_m";
  s += std::string(groups ? ",group,vehicle" : "") + (m.return_to_base ? ",sortie" : "") + "\n";
  for (const ExportUav& u : m.uavs) {
    for (std::size_t f = 0; f < u.sorties.size(); ++f) {
      for (std::size_t k = u.sorties[f].begin; k < u.sorties[f].end; ++k) {
        const ExportWaypoint& w = u.waypoints[k];
        s += csvField(std::to_string(u.id)) + "," + std::to_string(k) + "," +
             geometry::formatFixed(w.time_s, 3) + "," + metres(w.xy.x()) + "," + metres(w.xy.y()) +
             "," + deg(w.lon_lat.y()) + "," + deg(w.lon_lat.x()) + "," + cell(w.altitude_amsl_m) +
             "," + cell(w.altitude_above_home_m) + "," + cell(w.ground_m);
        if (groups) {
          s += "," + csvField(groupOf(m, u).name) + "," + planner::vehicleTypeName(u.vehicle);
        }
        if (m.return_to_base) s += "," + std::to_string(f + 1);
        s += "\n";
      }
    }
  }
  return s;
}

}  // namespace deroa::exporter::detail
