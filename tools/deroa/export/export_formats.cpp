// SPDX-License-Identifier: MIT
// The format writers of `deroa export`. Each takes a checked, georeferenced ExportMission and
// returns file texts; nothing here touches the disk.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "deroa/geometry/error.hpp"
#include "export/mission_export.hpp"
#include "render_paths.hpp"

namespace deroa::cli {

using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kDegreeDecimals = 9;  // 1e-9 deg ≈ 0.1 mm: far below the 1e-7 deg asked for

// MAVLink numbers (common.xml).
constexpr int kCmdNavWaypoint = 16;
constexpr int kCmdNavReturnToLaunch = 20;
constexpr int kCmdNavTakeoff = 22;
constexpr int kFrameGlobal = 0;              // MAV_FRAME_GLOBAL: altitude AMSL
constexpr int kFrameGlobalRelativeAlt = 3;   // MAV_FRAME_GLOBAL_RELATIVE_ALT: above home
constexpr int kAutopilotArduPilot = 3;       // MAV_AUTOPILOT_ARDUPILOTMEGA
constexpr int kAutopilotPx4 = 12;            // MAV_AUTOPILOT_PX4
constexpr int kTypeFixedWing = 1;            // MAV_TYPE_FIXED_WING
constexpr int kTypeQuadrotor = 2;            // MAV_TYPE_QUADROTOR
constexpr double kFixedWingTakeoffPitchDeg = 15.0;  // QGC's default minimum take-off pitch
constexpr int kQgcFenceActionHold = 2;       // QGCFencePolygon's default fenceAction

/// Fixed-point text without locale: the classic "." whatever the environment says.
std::string fixed(double v, int decimals) {
  if (v == 0.0) v = 0.0;  // no "-0.000"
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  return std::string(buf, r.ptr);
}

std::string deg(double v) { return fixed(v, kDegreeDecimals); }
std::string metres(double v) { return fixed(v, 3); }

/// A number for JSON rounded to `decimals` (nlohmann prints the shortest exact form of that).
double rounded(double v, int decimals) {
  const double f = std::pow(10.0, decimals);
  return std::round(v * f) / f;
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string hex2(double channel) {
  static const char* digits = "0123456789abcdef";
  const int v = std::max(0, std::min(255, static_cast<int>(std::lround(channel))));
  return {digits[v / 16], digits[v % 16]};
}

/// paths.png's colour of a UAV (BGR) as KML's aabbggrr.
std::string kmlColor(int id) {
  const cv::Scalar bgr = uavColor(id);
  return "ff" + hex2(bgr[0]) + hex2(bgr[1]) + hex2(bgr[2]);
}

/// The same as #rrggbb (GeoJSON "stroke", simplestyle-spec).
std::string webColor(int id) {
  const cv::Scalar bgr = uavColor(id);
  return "#" + hex2(bgr[2]) + hex2(bgr[1]) + hex2(bgr[0]);
}

/// The same for the same mission wherever its folder is, so identical runs export identically.
std::string title(const ExportMission& m) {
  return "deroa mission (seed " + std::to_string(m.seed) + ")";
}

/// A LineString needs two positions; a UAV that never left its start repeats it.
std::vector<ExportWaypoint> linePoints(const ExportUav& u) {
  std::vector<ExportWaypoint> p = u.waypoints;
  if (p.size() == 1) p.push_back(p.front());
  return p;
}

double acceptanceRadiusM(const ExportMission& m) { return 0.5 * m.spec.cell_size; }

// --- altitudes (fixed by resolveAltitudes in mission_export.cpp) ---

/// The altitude an autopilot file gives for a waypoint, in the frame of the options (both are
/// known there: prepareMission refuses the export otherwise).
double autopilotAltitude(const ExportWaypoint& w, const ExportOptions& o) {
  return o.altitude_frame == AltitudeFrame::Amsl ? w.altitude_amsl_m.value_or(kNaN)
                                                 : w.altitude_above_home_m.value_or(kNaN);
}

int autopilotFrame(const ExportOptions& o) {
  return o.altitude_frame == AltitudeFrame::Amsl ? kFrameGlobal : kFrameGlobalRelativeAlt;
}

/// Autopilot files need every altitude in their frame.
/// @throws InputError naming mission.json, the UAV and the option that would give it.
void requireAutopilotAltitudes(const ExportMission& m, const ExportOptions& o) {
  const std::string mission_file = (std::filesystem::path(m.source) / "mission.json").string();
  for (const ExportUav& u : m.uavs) {
    for (const ExportWaypoint& w : u.waypoints) {
      if (o.altitude_frame == AltitudeFrame::RelativeToHome && !w.altitude_above_home_m) {
        throw InputError(mission_file, "UAV " + std::to_string(u.id) +
                                           ": altitudes above the take-off point need its "
                                           "altitude, unknown without a DEM value there: give "
                                           "--home-alt-m");
      }
      if (o.altitude_frame == AltitudeFrame::Amsl && !w.altitude_amsl_m) {
        throw InputError(mission_file, "UAV " + std::to_string(u.id) +
                                           ": --altitude-frame amsl needs the ground altitude, "
                                           "unknown without a DEM: give --home-alt-m");
      }
    }
  }
}

/// True when every waypoint of every UAV has an altitude above mean sea level.
bool allAmslKnown(const ExportMission& m) {
  return std::all_of(m.uavs.begin(), m.uavs.end(), [](const ExportUav& u) {
    return std::all_of(u.waypoints.begin(), u.waypoints.end(),
                       [](const ExportWaypoint& w) { return w.altitude_amsl_m.has_value(); });
  });
}

std::string plannedAltitudeText(const ExportMission& m) {
  return metres(m.altitude_m) + (m.altitude_is_amsl ? " m above mean sea level"
                                                    : " m above ground level");
}

json optionalJson(const std::optional<double>& v) {
  return v ? json(rounded(*v, 3)) : json(nullptr);
}

// ------------------------------------------------------------------ QGroundControl .plan --

json params(const std::array<double, 7>& p) {
  json a = json::array();
  for (const double v : p) a.push_back(std::isnan(v) ? json(nullptr) : json(v));
  return a;
}

json simpleItem(int jump_id, int command, const std::array<double, 7>& p, bool has_altitude,
               const ExportOptions& o) {
  json item;
  item["type"] = "SimpleItem";
  item["command"] = command;
  item["frame"] = autopilotFrame(o);
  item["params"] = params(p);
  item["doJumpId"] = jump_id;
  item["autoContinue"] = true;
  if (has_altitude) {  // QGC writes these only for commands that carry an altitude
    item["AMSLAltAboveTerrain"] = nullptr;
    item["Altitude"] = p[6];
    // QGroundControlQmlGlobal::AltMode: 1 = relative to home, 2 = absolute (AMSL)
    item["AltitudeMode"] = o.altitude_frame == AltitudeFrame::Amsl ? 2 : 1;
  }
  return item;
}

json fencePolygon(const geometry::Ring& ring, bool inclusion) {
  json poly = json::array();
  for (const auto& p : ring) {
    poly.push_back({rounded(p.y(), kDegreeDecimals), rounded(p.x(), kDegreeDecimals)});
  }
  return {{"inclusion", inclusion}, {"polygon", std::move(poly)}, {"version", 1},
          {"fenceAction", kQgcFenceActionHold}};
}

std::string planFile(const ExportMission& m, const ExportUav& u, const ExportOptions& o) {
  const bool fixed_wing = o.vehicle == VehicleKind::FixedWing;
  const double lat0 = rounded(u.waypoints.front().lon_lat.y(), kDegreeDecimals);
  const double lon0 = rounded(u.waypoints.front().lon_lat.x(), kDegreeDecimals);
  json items = json::array();
  int jump = 1;
  items.push_back(simpleItem(jump++, kCmdNavTakeoff,
                             {fixed_wing ? kFixedWingTakeoffPitchDeg : 0.0, 0.0, 0.0, kNaN, lat0,
                              lon0, rounded(autopilotAltitude(u.waypoints.front(), o), 3)},
                             true, o));
  for (const ExportWaypoint& w : u.waypoints) {
    items.push_back(simpleItem(jump++, kCmdNavWaypoint,
                               {0.0, acceptanceRadiusM(m), 0.0, kNaN,
                                rounded(w.lon_lat.y(), kDegreeDecimals),
                                rounded(w.lon_lat.x(), kDegreeDecimals),
                                rounded(autopilotAltitude(w, o), 3)},
                               true, o));
  }
  items.push_back(simpleItem(jump++, kCmdNavReturnToLaunch, {0, 0, 0, 0, 0, 0, 0}, false, o));

  json mission;
  mission["version"] = 2;
  mission["firmwareType"] = o.firmware == Firmware::Px4 ? kAutopilotPx4 : kAutopilotArduPilot;
  mission["vehicleType"] = fixed_wing ? kTypeFixedWing : kTypeQuadrotor;
  mission["cruiseSpeed"] = m.speed_mps;
  mission["hoverSpeed"] = m.speed_mps;
  mission["globalPlanAltitudeMode"] = o.altitude_frame == AltitudeFrame::Amsl ? 2 : 1;
  // QGC needs a number here; 0 when the take-off altitude is unknown (no DEM, no --home-alt-m).
  mission["plannedHomePosition"] = {lat0, lon0, rounded(u.home_amsl_m.value_or(0.0), 3)};
  mission["items"] = std::move(items);

  json polygons = json::array();
  polygons.push_back(fencePolygon(m.search_area.outer, true));
  // QGC fence polygons have no holes: a hole in a no-fly zone stays fenced (conservative).
  for (const auto& p : m.no_fly) polygons.push_back(fencePolygon(p.outer, false));

  json plan;
  plan["fileType"] = "Plan";
  plan["version"] = 1;
  plan["groundStation"] = "deroa";
  plan["mission"] = std::move(mission);
  plan["geoFence"] = {
      {"version", 2}, {"polygons", std::move(polygons)}, {"circles", json::array()}};
  plan["rallyPoints"] = {{"version", 2}, {"points", json::array()}};
  return plan.dump(4) + "\n";
}

// ------------------------------------------------------------------------ QGC WPL 110 --

std::string wplLine(int index, bool current, int frame, int command,
                    const std::array<double, 4>& p, double lat, double lon, double alt) {
  std::string s = std::to_string(index) + "\t" + (current ? "1" : "0") + "\t" +
                  std::to_string(frame) + "\t" + std::to_string(command);
  for (const double v : p) s += "\t" + fixed(v, 6);
  s += "\t" + deg(lat) + "\t" + deg(lon) + "\t" + metres(alt) + "\t1\n";
  return s;
}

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
  s += wplLine(i++, false, frame, kCmdNavTakeoff, {pitch, 0, 0, 0}, lat0, lon0,
               autopilotAltitude(u.waypoints.front(), o));
  for (const ExportWaypoint& w : u.waypoints) {
    s += wplLine(i++, false, frame, kCmdNavWaypoint, {0, acceptanceRadiusM(m), 0, 0},
                 w.lon_lat.y(), w.lon_lat.x(), autopilotAltitude(w, o));
  }
  s += wplLine(i++, false, frame, kCmdNavReturnToLaunch, {0, 0, 0, 0}, 0, 0, 0);
  return s;
}

// ---------------------------------------------------------------------------- GeoJSON --

json lonLatRing(const geometry::Ring& r) {
  json a = json::array();
  for (const auto& p : r) {
    a.push_back({rounded(p.x(), kDegreeDecimals), rounded(p.y(), kDegreeDecimals)});
  }
  a.push_back(a.front());  // RFC 7946 rings are closed
  return a;
}

json polygonGeometry(const LonLatPolygon& p) {
  json rings = json::array();
  rings.push_back(lonLatRing(p.outer));
  for (const auto& h : p.holes) rings.push_back(lonLatRing(h));
  return {{"type", "Polygon"}, {"coordinates", std::move(rings)}};
}

std::string geoJsonFile(const ExportMission& m) {
  const bool with_z = allAmslKnown(m);
  json features = json::array();
  for (const ExportUav& u : m.uavs) {
    json coords = json::array();
    for (const ExportWaypoint& w : linePoints(u)) {
      json position = {rounded(w.lon_lat.x(), kDegreeDecimals),
                       rounded(w.lon_lat.y(), kDegreeDecimals)};
      if (with_z) position.push_back(rounded(*w.altitude_amsl_m, 3));
      coords.push_back(std::move(position));
    }
    json props;
    props["kind"] = "uav_path";
    props["uav"] = u.id;
    props["status"] = u.status;
    props["failure_time_s"] = u.failure_time_s ? json(*u.failure_time_s) : json(nullptr);
    props["altitude_m"] = m.altitude_m;
    props["altitude_reference"] = m.altitude_is_amsl ? "above mean sea level"
                                                     : "above ground level";
    props["z"] = with_z ? json("flown altitude above mean sea level [m]") : json(nullptr);
    props["home_altitude_amsl_m"] = optionalJson(u.home_amsl_m);
    props["min_ground_clearance_m"] = optionalJson(u.min_ground_clearance_m);
    props["max_height_above_ground_m"] = optionalJson(u.max_height_above_ground_m);
    props["turns"] = u.turns;
    props["turns_before_simplification"] = u.turns_before_simplification;
    props["waypoints"] = u.waypoints.size();
    props["path_length_m"] = u.path_length_m;
    props["min_clearance_m"] =
        std::isinf(u.min_clearance_m) ? json(nullptr) : json(rounded(u.min_clearance_m, 3));
    // mission.json has no per-UAV value: this is the fleet's Eq. 9 figure, named as such.
    props["fleet_discovery_probability_eq9"] =
        m.fleet_discovery_probability ? json(*m.fleet_discovery_probability) : json(nullptr);
    props["stroke"] = webColor(u.id);
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "LineString"}, {"coordinates", std::move(coords)}}},
                        {"properties", std::move(props)}});
  }
  for (std::size_t i = 0; i < m.no_fly.size(); ++i) {
    features.push_back({{"type", "Feature"},
                        {"geometry", polygonGeometry(m.no_fly[i])},
                        {"properties", {{"kind", "no_fly"},
                                        {"index", i + 1},
                                        {"safety_margin_m", m.margin_m},
                                        {"fill", "#808080"}}}});
  }
  features.push_back({{"type", "Feature"},
                      {"geometry", polygonGeometry(m.search_area)},
                      {"properties", {{"kind", "search_area"}, {"fill-opacity", 0.0}}}});
  json fc;
  fc["type"] = "FeatureCollection";
  fc["name"] = title(m);
  fc["features"] = std::move(features);
  return fc.dump(1) + "\n";
}

// -------------------------------------------------------------------------------- KML --

std::string kmlCoords(const geometry::Ring& r, bool close) {
  std::string s;
  for (const auto& p : r) s += deg(p.x()) + "," + deg(p.y()) + ",0 ";
  if (close && !r.empty()) s += deg(r.front().x()) + "," + deg(r.front().y()) + ",0";
  return s;
}

std::string kmlFile(const ExportMission& m) {
  // Absolute altitudes when they are known; else the planned height over the ground.
  const bool absolute = allAmslKnown(m);
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n"
    << "<name>" << xmlEscape(title(m)) << "</name>\n";
  for (const ExportUav& u : m.uavs) {
    s << "<Style id=\"uav-" << u.id << "\"><LineStyle><color>" << kmlColor(u.id)
      << "</color><width>3</width></LineStyle></Style>\n";
  }
  s << "<Style id=\"no-fly\"><LineStyle><color>ff000000</color><width>1.5</width></LineStyle>"
       "<PolyStyle><color>80808080</color></PolyStyle></Style>\n"
    << "<Style id=\"search-area\"><LineStyle><color>ff0000ff</color><width>2</width></LineStyle>"
       "<PolyStyle><fill>0</fill></PolyStyle></Style>\n";
  s << "<Folder><name>UAV paths</name>\n";
  for (const ExportUav& u : m.uavs) {
    const std::string failed =
        u.failure_time_s ? ", failed at " + fixed(*u.failure_time_s, 1) + " s" : std::string();
    s << "<Placemark><name>UAV " << u.id << "</name>\n<description>"
      << xmlEscape(u.status + failed + "; " + std::to_string(u.waypoints.size()) +
                   " waypoints, " + std::to_string(u.turns) + " turns; planned altitude " +
                   plannedAltitudeText(m))
      << "</description>\n<styleUrl>#uav-" << u.id << "</styleUrl>\n<ExtendedData>"
      << "<Data name=\"uav\"><value>" << u.id << "</value></Data>"
      << "<Data name=\"status\"><value>" << xmlEscape(u.status) << "</value></Data>"
      << "<Data name=\"altitude_m\"><value>" << metres(m.altitude_m) << "</value></Data>"
      << "<Data name=\"turns\"><value>" << u.turns << "</value></Data>"
      << "</ExtendedData>\n<LineString><tessellate>0</tessellate>"
      << "<altitudeMode>" << (absolute ? "absolute" : "relativeToGround")
      << "</altitudeMode>\n<coordinates>";
    for (const ExportWaypoint& w : linePoints(u)) {
      s << deg(w.lon_lat.x()) << "," << deg(w.lon_lat.y()) << ","
        << metres(absolute ? *w.altitude_amsl_m : m.altitude_m) << " ";
    }
    s << "</coordinates>\n</LineString></Placemark>\n";
  }
  s << "</Folder>\n<Folder><name>No-fly zones</name>\n";
  for (std::size_t i = 0; i < m.no_fly.size(); ++i) {
    const LonLatPolygon& p = m.no_fly[i];
    s << "<Placemark><name>No-fly " << i + 1 << "</name><styleUrl>#no-fly</styleUrl>\n"
      << "<Polygon><tessellate>1</tessellate><altitudeMode>clampToGround</altitudeMode>\n"
      << "<outerBoundaryIs><LinearRing><coordinates>" << kmlCoords(p.outer, true)
      << "</coordinates></LinearRing></outerBoundaryIs>\n";
    for (const auto& h : p.holes) {
      s << "<innerBoundaryIs><LinearRing><coordinates>" << kmlCoords(h, true)
        << "</coordinates></LinearRing></innerBoundaryIs>\n";
    }
    s << "</Polygon></Placemark>\n";
  }
  s << "</Folder>\n<Folder><name>Search area</name>\n"
    << "<Placemark><name>Search area</name><styleUrl>#search-area</styleUrl>\n"
    << "<Polygon><tessellate>1</tessellate><altitudeMode>clampToGround</altitudeMode>\n"
    << "<outerBoundaryIs><LinearRing><coordinates>" << kmlCoords(m.search_area.outer, true)
    << "</coordinates></LinearRing></outerBoundaryIs>\n</Polygon></Placemark>\n</Folder>\n"
    << "</Document>\n</kml>\n";
  return s.str();
}

// -------------------------------------------------------------------------------- GPX --

std::string gpxFile(const ExportMission& m) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<gpx version=\"1.1\" creator=\"deroa\" xmlns=\"http://www.topografix.com/GPX/1/1\" "
       "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:schemaLocation=\"http://www.topografix.com/GPX/1/1 "
       "http://www.topografix.com/GPX/1/1/gpx.xsd\">\n"
    << "<metadata><name>" << xmlEscape(title(m)) << "</name><desc>"
    << xmlEscape("UAV search paths; planned altitude " + plannedAltitudeText(m) +
                 "; ele = flown altitude above mean sea level, left out where unknown")
    << "</desc></metadata>\n";
  for (const ExportUav& u : m.uavs) {
    s << "<trk><name>UAV " << u.id << "</name><desc>" << xmlEscape(u.status) << "</desc>"
      << "<type>uav path</type>\n<trkseg>\n";
    for (const ExportWaypoint& w : u.waypoints) {
      s << "<trkpt lat=\"" << deg(w.lon_lat.y()) << "\" lon=\"" << deg(w.lon_lat.x()) << "\">";
      if (w.altitude_amsl_m) s << "<ele>" << metres(*w.altitude_amsl_m) << "</ele>";
      s << "</trkpt>\n";
    }
    s << "</trkseg>\n</trk>\n";
  }
  s << "</gpx>\n";
  return s.str();
}

// -------------------------------------------------------------------------------- CSV --

std::string csvFile(const ExportMission& m) {
  auto cell = [](const std::optional<double>& v) { return v ? metres(*v) : std::string(); };
  std::string s = "uav,seq,time_s,x,y,lat,lon,alt_amsl_m,alt_above_home_m,ground_m\n";
  for (const ExportUav& u : m.uavs) {
    for (std::size_t k = 0; k < u.waypoints.size(); ++k) {
      const ExportWaypoint& w = u.waypoints[k];
      s += csvField(std::to_string(u.id)) + "," + std::to_string(k) + "," + fixed(w.time_s, 3) +
           "," + metres(w.xy.x()) + "," + metres(w.xy.y()) + "," + deg(w.lon_lat.y()) + "," +
           deg(w.lon_lat.x()) + "," + cell(w.altitude_amsl_m) + "," +
           cell(w.altitude_above_home_m) + "," + cell(w.ground_m) + "\n";
    }
  }
  return s;
}

}  // namespace

std::vector<ExportFile> renderFormat(const ExportMission& mission,
                                     ExportFormat format,
                                     const ExportOptions& options) {
  if (format == ExportFormat::Plan || format == ExportFormat::Wpl) {
    requireAutopilotAltitudes(mission, options);
  }
  std::vector<ExportFile> files;
  switch (format) {
    case ExportFormat::Plan:
      for (const auto& u : mission.uavs) {
        files.push_back({"uav-" + std::to_string(u.id) + ".plan", planFile(mission, u, options)});
      }
      break;
    case ExportFormat::Wpl:
      for (const auto& u : mission.uavs) {
        files.push_back(
            {"uav-" + std::to_string(u.id) + ".waypoints", wplFile(mission, u, options)});
      }
      break;
    case ExportFormat::Kml:
      files.push_back({"mission.kml", kmlFile(mission)});
      break;
    case ExportFormat::GeoJson:
      files.push_back({"mission.geojson", geoJsonFile(mission)});
      break;
    case ExportFormat::Gpx:
      files.push_back({"mission.gpx", gpxFile(mission)});
      break;
    case ExportFormat::Csv:
      files.push_back({"mission.csv", csvFile(mission)});
      break;
  }
  return files;
}

}  // namespace deroa::cli
