// SPDX-License-Identifier: MIT
// GPX 1.1 for the fleet.
#include <sstream>

#include "deroa/geometry/iso_time.hpp"

#include "format_text.hpp"

namespace deroa::exporter::detail {

using nlohmann::json;

std::string gpxFile(const ExportMission& m) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<gpx version=\"1.1\" creator=\"deroa\" xmlns=\"http://www.topografix.com/GPX/1/1\" "
       "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:schemaLocation=\"http://www.topografix.com/GPX/1/1 "
       "http://www.topografix.com/GPX/1/1/gpx.xsd\">\n"
    << "<metadata><name>" << xmlEscape(title(m)) << "</name><desc>"
    << xmlEscape(
           "UAV search paths; planned altitude " + plannedAltitudeText(m) +
           "; ele = flown altitude above mean sea level, left out where unknown; time = planned "
           "arrival (with mission.start_time)")
    << "</desc></metadata>\n";
  for (const ExportUav& u : m.uavs) {
    const std::string group = m.groups.empty() ? std::string()
                                               : "; group " + groupOf(m, u).name + ", " +
                                                     planner::vehicleTypeName(u.vehicle);
    s << "<trk><name>UAV " << u.id << "</name><desc>" << xmlEscape(u.status + group) << "</desc>"
      << "<type>uav path</type>\n";
    for (const ExportSortie& f : u.sorties) {  // one segment per sortie
      s << "<trkseg>\n";
      for (std::size_t k = f.begin; k < f.end; ++k) {
        const ExportWaypoint& w = u.waypoints[k];
        s << "<trkpt lat=\"" << deg(w.lon_lat.y()) << "\" lon=\"" << deg(w.lon_lat.x()) << "\">";
        if (w.altitude_amsl_m) s << "<ele>" << metres(*w.altitude_amsl_m) << "</ele>";
        if (m.start_unix_s)
          s << "<time>" << geometry::formatIsoTime(*m.start_unix_s + w.time_s) << "</time>";
        s << "</trkpt>\n";
      }
      s << "</trkseg>\n";
    }
    s << "</trk>\n";
  }
  s << "</gpx>\n";
  return s.str();
}

}  // namespace deroa::exporter::detail
