// SPDX-License-Identifier: MIT
// KML 2.2 for the fleet.
#include <sstream>

#include "deroa/geometry/format.hpp"

#include "format_text.hpp"

namespace deroa::exporter::detail {

using nlohmann::json;

namespace {

std::string kmlCoords(const geometry::Ring& r, bool close) {
  std::string s;
  for (const auto& p : r) s += deg(p.x()) + "," + deg(p.y()) + ",0 ";
  if (close && !r.empty()) s += deg(r.front().x()) + "," + deg(r.front().y()) + ",0";
  return s;
}

/// The line width of a group's paths [px]: groups differ in width (KML lines have no dashes),
/// UAVs in colour.
const char* groupLineWidth(int group) {
  static const char* widths[] = {"3", "6", "1.5", "4.5"};
  return widths[group % 4];
}

/// One path of UAV `u` as a Placemark: all of it (`sortie` 0) or its sortie `sortie` (1-based),
/// `waypoints` long.
void pathPlacemark(std::ostringstream& s, const ExportMission& m, const ExportUav& u,
                   const std::vector<ExportWaypoint>& points, std::size_t waypoints, int sortie) {
  // Absolute altitudes when they are known; else the planned height over the ground.
  const bool absolute = allAmslKnown(m);
  const std::string failed =
      u.failure_time_s ? ", failed at " + geometry::formatFixed(*u.failure_time_s, 1) + " s"
                       : std::string();
  const std::string name =
      "UAV " + std::to_string(u.id) + (sortie > 0 ? ", sortie " + std::to_string(sortie) : "");
  s << "<Placemark><name>" << name << "</name>\n<description>"
    << xmlEscape(u.status + failed + "; " + std::to_string(waypoints) + " waypoints, " +
                 std::to_string(u.turns) + " turns; planned altitude " + plannedAltitudeText(m, u))
    << "</description>\n<styleUrl>#uav-" << u.id << "</styleUrl>\n<ExtendedData>"
    << "<Data name=\"uav\"><value>" << u.id << "</value></Data>"
    << "<Data name=\"status\"><value>" << xmlEscape(u.status) << "</value></Data>"
    << "<Data name=\"altitude_m\"><value>" << metres(u.altitude_m) << "</value></Data>"
    << "<Data name=\"turns\"><value>" << u.turns << "</value></Data>";
  if (!m.groups.empty()) {
    s << "<Data name=\"group\"><value>" << xmlEscape(groupOf(m, u).name) << "</value></Data>"
      << "<Data name=\"vehicle\"><value>" << planner::vehicleTypeName(u.vehicle)
      << "</value></Data>";
  }
  if (sortie > 0) s << "<Data name=\"sortie\"><value>" << sortie << "</value></Data>";
  s << "</ExtendedData>\n<LineString><tessellate>0</tessellate>"
    << "<altitudeMode>" << (absolute ? "absolute" : "relativeToGround")
    << "</altitudeMode>\n<coordinates>";
  for (const ExportWaypoint& w : points) {
    s << deg(w.lon_lat.x()) << "," << deg(w.lon_lat.y()) << ","
      << metres(absolute ? *w.altitude_amsl_m : u.altitude_m) << " ";
  }
  s << "</coordinates>\n</LineString></Placemark>\n";
}

/// UAV `u`'s paths: one Placemark, or one per sortie with fleet.return_to_base.
void uavPlacemarks(std::ostringstream& s, const ExportMission& m, const ExportUav& u) {
  if (!m.return_to_base) {
    pathPlacemark(s, m, u, linePoints(u), u.waypoints.size(), 0);
    return;
  }
  for (std::size_t f = 0; f < u.sorties.size(); ++f) {
    const ExportSortie& sortie = u.sorties[f];
    pathPlacemark(s, m, u, linePoints(u, sortie), sortie.end - sortie.begin,
                  static_cast<int>(f) + 1);
  }
}

// A polygon (holes too) on the ground, as a Placemark.
void polygonPlacemark(std::ostream& s, const std::string& name, const char* style,
                      const LonLatPolygon& p) {
  s << "<Placemark><name>" << xmlEscape(name) << "</name><styleUrl>" << style << "</styleUrl>\n"
    << "<Polygon><tessellate>1</tessellate><altitudeMode>clampToGround</altitudeMode>\n"
    << "<outerBoundaryIs><LinearRing><coordinates>" << kmlCoords(p.outer, true)
    << "</coordinates></LinearRing></outerBoundaryIs>\n";
  for (const auto& h : p.holes) {
    s << "<innerBoundaryIs><LinearRing><coordinates>" << kmlCoords(h, true)
      << "</coordinates></LinearRing></innerBoundaryIs>\n";
  }
  s << "</Polygon></Placemark>\n";
}

}  // namespace

std::string kmlFile(const ExportMission& m) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n"
    << "<name>" << xmlEscape(title(m)) << "</name>\n";
  for (const ExportUav& u : m.uavs) {
    s << "<Style id=\"uav-" << u.id << "\"><LineStyle><color>" << kmlColor(u.id)
      << "</color><width>" << groupLineWidth(u.group) << "</width></LineStyle></Style>\n";
  }
  s << "<Style id=\"no-fly\"><LineStyle><color>ff000000</color><width>1.5</width></LineStyle>"
       "<PolyStyle><color>80808080</color></PolyStyle></Style>\n"
    << "<Style id=\"search-area\"><LineStyle><color>ff0000ff</color><width>2</width></LineStyle>"
       "<PolyStyle><fill>0</fill></PolyStyle></Style>\n";
  if (m.groups.empty()) {
    s << "<Folder><name>UAV paths</name>\n";
    for (const ExportUav& u : m.uavs) uavPlacemarks(s, m, u);
    s << "</Folder>\n";
  }
  for (std::size_t g = 0; g < m.groups.size(); ++g) {  // a folder per group, named after it
    s << "<Folder><name>" << xmlEscape(m.groups[g].name) << "</name>\n";
    for (const ExportUav& u : m.uavs) {
      if (static_cast<std::size_t>(u.group) == g) uavPlacemarks(s, m, u);
    }
    s << "</Folder>\n";
  }
  s << "<Folder><name>No-fly zones</name>\n";
  for (std::size_t i = 0; i < m.no_fly.size(); ++i) {
    polygonPlacemark(s, "No-fly " + std::to_string(i + 1), "#no-fly", m.no_fly[i]);
  }
  s << "</Folder>\n<Folder><name>Search area</name>\n";
  for (std::size_t i = 0; i < m.search_area.size(); ++i) {
    polygonPlacemark(
        s, m.search_area.size() == 1 ? "Search area" : "Search area " + std::to_string(i + 1),
        "#search-area", m.search_area[i]);
  }
  s << "</Folder>\n"
    << "</Document>\n</kml>\n";
  return s.str();
}

}  // namespace deroa::exporter::detail
