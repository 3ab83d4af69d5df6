// SPDX-License-Identifier: MIT
#include "export/mission_export.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "deroa/geometry/atomic_file.hpp"
#include "deroa/geometry/crs_transform.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/input_file.hpp"

namespace deroa::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// --- strict access to the JSON documents: every miss names the file and the key path ---

const json& member(const json& j, const char* key, const std::string& file,
                   const std::string& path) {
  if (!j.is_object() || !j.contains(key)) {
    throw InputError(file, "key '" + path + key + "' is missing");
  }
  return j.at(key);
}

double number(const json& j, const char* key, const std::string& file, const std::string& path) {
  const json& v = member(j, key, file, path);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw InputError(file, "key '" + path + key + "' must be a finite number, found " + v.dump());
  }
  return v.get<double>();
}

int integer(const json& j, const char* key, const std::string& file, const std::string& path) {
  const json& v = member(j, key, file, path);
  if (!v.is_number_integer() || v.get<std::int64_t>() < std::numeric_limits<int>::min() ||
      v.get<std::int64_t>() > std::numeric_limits<int>::max()) {
    throw InputError(file, "key '" + path + key + "' must be an integer of at most 9 digits, "
                                                  "found " + v.dump());
  }
  return v.get<int>();
}

/// A number that may be absent or null (then empty).
std::optional<double> optionalNumber(const json& j, const char* key, const std::string& file,
                                     const std::string& path) {
  if (!j.is_object() || !j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return number(j, key, file, path);
}

const json& array(const json& j, const char* key, const std::string& file,
                  const std::string& path) {
  const json& v = member(j, key, file, path);
  if (!v.is_array()) throw InputError(file, "key '" + path + key + "' must be an array");
  return v;
}

Eigen::Vector2d point(const json& v, const std::string& file, const std::string& where) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
    throw InputError(file, "'" + where + "' must be an [x, y] pair, found " + v.dump());
  }
  return {v[0].get<double>(), v[1].get<double>()};
}

geometry::Ring ring(const json& v, const std::string& file, const std::string& where) {
  if (!v.is_array()) throw InputError(file, "'" + where + "' must be an array of [x, y]");
  geometry::Ring r;
  for (std::size_t i = 0; i < v.size(); ++i) {
    r.push_back(point(v[i], file, where + "[" + std::to_string(i) + "]"));
  }
  return r;
}

json readJson(const fs::path& file) {
  const std::string text = geometry::readInputFile(file, "a JSON file");
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(file.string(), std::string("not valid JSON (") + e.what() + ")");
  }
}

std::string xyText(const Eigen::Vector2d& p) {
  std::ostringstream s;
  if (p.cwiseAbs().maxCoeff() < 1e12) s << std::fixed;  // else scientific: no 300-digit numbers
  s.precision(1);
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

double signedArea(const geometry::Ring& r) {
  double a = 0.0;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) {
    const auto& p = r[i];
    const auto& q = r[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

void orient(geometry::Ring& r, bool ccw) {
  if ((signedArea(r) > 0.0) != ccw) std::reverse(r.begin(), r.end());
}

/// The map extent as a ring, each edge cut into pieces so that its curvature in WGS 84 shows.
geometry::Ring extentRing(const geometry::GridSpec& spec) {
  constexpr int kPiecesPerEdge = 8;
  const Eigen::Vector2d corners[4] = {{spec.minX(), spec.minY()},
                                      {spec.maxX(), spec.minY()},
                                      {spec.maxX(), spec.maxY()},
                                      {spec.minX(), spec.maxY()}};
  geometry::Ring r;
  for (int e = 0; e < 4; ++e) {
    const Eigen::Vector2d& a = corners[e];
    const Eigen::Vector2d& b = corners[(e + 1) % 4];
    for (int k = 0; k < kPiecesPerEdge; ++k) {
      r.push_back(a + (b - a) * (double(k) / kPiecesPerEdge));
    }
  }
  return r;
}

std::string metresText(double v) {
  std::ostringstream s;
  s << std::fixed;
  s.precision(1);
  s << v;
  return s.str();
}

/// The highest of the ground values that exist, or empty when none does.
std::optional<double> highest(std::initializer_list<std::optional<double>> values) {
  std::optional<double> top;
  for (const auto& v : values) {
    if (v && (!top || *v > *top)) top = v;
  }
  return top;
}

/// Raises altitudes (never lowers them) so that no leg climbs or descends more steeply than
/// `gradient` (rise over run): the least such envelope, max over j of z_j − gradient·|s_j − s_k|
/// along the path, found by one pass each way. Returns how many waypoints were raised.
int limitClimb(std::vector<ExportWaypoint>& w, double gradient) {
  const std::size_t n = w.size();
  std::vector<double> before(n);
  for (std::size_t k = 0; k < n; ++k) before[k] = w[k].altitude_amsl_m.value_or(0.0);
  auto relax = [&](std::size_t k, std::size_t from) {
    if (!w[k].altitude_amsl_m || !w[from].altitude_amsl_m) return;
    const double run = (w[k].xy - w[from].xy).norm();
    w[k].altitude_amsl_m = std::max(*w[k].altitude_amsl_m, *w[from].altitude_amsl_m - gradient * run);
  };
  for (std::size_t k = 1; k < n; ++k) relax(k, k - 1);
  for (std::size_t k = n - 1; k-- > 0;) relax(k, k + 1);
  int raised = 0;
  for (std::size_t k = 0; k < n; ++k) {
    raised += w[k].altitude_amsl_m && *w[k].altitude_amsl_m > before[k] + 1e-9 ? 1 : 0;
  }
  return raised;
}

/// The altitudes one UAV flies (see loadMissionDir) and its clearance over the ground. Leaves
/// an altitude empty when it cannot be known; the autopilot writers refuse those
/// (requireAutopilotAltitudes), the others leave them out.
void resolveAltitudes(const ExportMission& m, ExportUav& u, const ExportOptions& options,
                      const std::string& mission_file) {
  u.home_amsl_m = options.home_altitude_amsl_m ? options.home_altitude_amsl_m
                                               : u.waypoints.front().ground_m;
  const std::size_t n = u.waypoints.size();
  std::vector<bool> has_ground(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    ExportWaypoint& w = u.waypoints[k];
    // h above the highest ground of both legs meeting here: straight legs between such
    // waypoints never come closer than h to the ground they cross.
    const std::optional<double> ground =
        highest({w.ground_m, w.leg_max_ground_m,
                 k > 0 ? u.waypoints[k - 1].leg_max_ground_m : std::nullopt});
    if (m.altitude_is_amsl) {
      w.altitude_amsl_m = m.altitude_m;
    } else if (ground) {
      w.altitude_amsl_m = *ground + m.altitude_m;
      has_ground[k] = true;
    } else if (u.home_amsl_m) {
      w.altitude_amsl_m = *u.home_amsl_m + m.altitude_m;  // no DEM here: flat at h above home
    }
  }
  if (m.max_climb_deg < 90.0) {
    u.raised_for_climb = limitClimb(u.waypoints, std::tan(m.max_climb_deg * M_PI / 180.0));
  }
  for (std::size_t k = 0; k < n; ++k) {
    ExportWaypoint& w = u.waypoints[k];
    if (w.altitude_amsl_m && u.home_amsl_m) {
      w.altitude_above_home_m = *w.altitude_amsl_m - *u.home_amsl_m;
    } else if (!m.altitude_is_amsl && !has_ground[k]) {
      w.altitude_above_home_m = m.altitude_m;
    }
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const ExportWaypoint& a = u.waypoints[k];
    const ExportWaypoint& b = u.waypoints[k + 1];
    if (a.altitude_amsl_m && b.altitude_amsl_m) {
      const double run = (b.xy - a.xy).norm();
      const double deg =
          std::atan2(*b.altitude_amsl_m - *a.altitude_amsl_m, run) * 180.0 / M_PI;
      if (!u.steepest_leg_deg || std::abs(deg) > std::abs(*u.steepest_leg_deg)) {
        u.steepest_leg_deg = deg;
        u.steepest_leg = static_cast<int>(k) + 1;
      }
    }
    if (!a.leg_max_ground_m || !a.altitude_amsl_m || !b.altitude_amsl_m) continue;
    const double clearance =
        std::min(*a.altitude_amsl_m, *b.altitude_amsl_m) - *a.leg_max_ground_m;
    if (clearance < 0.0) {
      throw InputError(mission_file,
                       "UAV " + std::to_string(u.id) + ": leg " + std::to_string(k + 1) +
                           " flies " + metresText(-clearance) +
                           " m below the highest ground it crosses (" +
                           metresText(*a.leg_max_ground_m) + " m AMSL in the map's elevation "
                           "band) at " + metresText(m.altitude_m) +
                           (m.altitude_is_amsl ? " m AMSL" : " m above the take-off point") +
                           "; nothing exported");
    }
    if (!u.min_ground_clearance_m || clearance < *u.min_ground_clearance_m) {
      u.min_ground_clearance_m = clearance;
    }
    if (a.leg_min_ground_m) {
      const double height =
          std::max(*a.altitude_amsl_m, *b.altitude_amsl_m) - *a.leg_min_ground_m;
      u.max_height_above_ground_m = std::max(u.max_height_above_ground_m.value_or(height), height);
    }
  }
}

// mission.json rounds positions to 1 mm and times to 1 ms.
constexpr double kPositionToleranceM = 0.002;
constexpr double kTimeToleranceS = 0.002;

std::string cellText(geometry::Cell c) {
  return "[" + std::to_string(c.row) + ", " + std::to_string(c.col) + "]";
}

std::string secondsText(double t) {
  std::ostringstream s;
  s << std::fixed;
  s.precision(3);
  s << t << " s";
  return s.str();
}

geometry::Cell cellOf(const json& j, const std::string& file, const std::string& where) {
  return {integer(j, "row", file, where), integer(j, "col", file, where)};
}

/// Whether `xy` lies in `cell` (its edges widened by the rounding of mission.json).
bool inCell(const geometry::GridSpec& spec, geometry::Cell cell, const Eigen::Vector2d& xy) {
  const Eigen::Vector2d d = (xy - geometry::cellCenter(spec, cell)).cwiseAbs();
  return d.maxCoeff() <= 0.5 * spec.cell_size + kPositionToleranceM;
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

struct TrackStep {
  geometry::Cell cell;
  double t_s = 0.0;
  Eigen::Vector2d xy{0.0, 0.0};
};

/// The cell track of one UAV: on the map, at cell centres, one step to a neighbouring cell at
/// a time, times increasing from 0 to at most the mission's duration. `name` is "UAV <id>".
std::vector<TrackStep> readTrack(const json& ju, const std::string& where,
                                 const std::string& name, const ExportMission& m,
                                 const std::string& file) {
  const json& points = array(ju, "track", file, where);
  if (points.empty()) throw InputError(file, "key '" + where + "track' is empty");
  std::vector<TrackStep> track;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::string wk = where + "track[" + std::to_string(k) + "].";
    const std::string at = name + ", track point " + std::to_string(k) + " (" +
                           wk.substr(0, wk.size() - 1) + "): ";
    TrackStep p;
    p.cell = cellOf(points[k], file, wk);
    p.t_s = number(points[k], "t_s", file, wk);
    p.xy = {number(points[k], "x", file, wk), number(points[k], "y", file, wk)};
    if (!m.spec.contains(p.cell)) {
      throw InputError(file, at + "cell " + cellText(p.cell) + " is off the map (" +
                                 std::to_string(m.spec.rows) + " x " +
                                 std::to_string(m.spec.cols) + " cells)");
    }
    if ((p.xy - geometry::cellCenter(m.spec, p.cell)).norm() > kPositionToleranceM) {
      throw InputError(file, at + "position " + xyText(p.xy) + " is not the centre of its cell " +
                                 cellText(p.cell));
    }
    if (k == 0 ? p.t_s < 0.0 : p.t_s <= track.back().t_s) {
      throw InputError(file, at + "time " + secondsText(p.t_s) +
                                 (k == 0 ? " is before the mission start"
                                         : " is not after the previous point's " +
                                               secondsText(track.back().t_s)));
    }
    if (p.t_s > m.duration_s + kTimeToleranceS) {
      throw InputError(file, at + "time " + secondsText(p.t_s) + " is after the end of the "
                                 "mission (scenario.duration_s " + secondsText(m.duration_s) + ")");
    }
    if (k > 0) {
      const geometry::Cell q = track.back().cell;
      const int dr = std::abs(p.cell.row - q.row);
      const int dc = std::abs(p.cell.col - q.col);
      if (std::max(dr, dc) != 1) {
        throw InputError(file, at + "cell " + cellText(p.cell) + " is not a neighbour of the "
                                   "previous point's cell " + cellText(q));
      }
    }
    track.push_back(p);
  }
  return track;
}

/// One UAV of mission.json. Every waypoint lies on the map inside its cell; a track waypoint
/// is the track point it names (cell, position, time), a terrain-following one lies on the leg
/// between the track waypoints around it; times increase; the path starts and ends where the
/// track does.
ExportUav readUav(const json& ju, const std::string& where, const ExportMission& m,
                  const std::string& file) {
  ExportUav u;
  u.id = integer(ju, "id", file, where);
  if (u.id < 1) throw InputError(file, "key '" + where + "id' must be >= 1 (1-based)");
  const std::string name = "UAV " + std::to_string(u.id);
  const json& status = member(ju, "status", file, where);
  if (!status.is_string()) throw InputError(file, "key '" + where + "status' must be a string");
  u.status = status.get<std::string>();
  const json& fail = member(ju, "failure_time_s", file, where);
  if (!fail.is_null()) u.failure_time_s = number(ju, "failure_time_s", file, where);
  u.turns = integer(ju, "turns_after_simplification", file, where);
  u.turns_before_simplification = integer(ju, "turns_before_simplification", file, where);
  u.path_length_m = number(ju, "path_length_m", file, where);
  const json& wps = array(ju, "waypoints", file, where);
  if (wps.empty()) throw InputError(file, "key '" + where + "waypoints' is empty");
  const std::vector<TrackStep> track = readTrack(ju, where, name, m, file);
  std::optional<std::size_t> last_on_track;  // waypoint index of the latest track waypoint
  int previous = 0;                          // and its track_index
  std::vector<std::size_t> following;        // terrain-following waypoints since then
  for (std::size_t k = 0; k < wps.size(); ++k) {
    const std::string wk = where + "waypoints[" + std::to_string(k) + "].";
    const std::string at = name + ", waypoint " + std::to_string(k + 1) + " (" +
                           wk.substr(0, wk.size() - 1) + "): ";
    ExportWaypoint w;
    w.xy = {number(wps[k], "x", file, wk), number(wps[k], "y", file, wk)};
    w.time_s = number(wps[k], "t_s", file, wk);
    w.ground_m = optionalNumber(wps[k], "ground_m", file, wk);
    w.leg_max_ground_m = optionalNumber(wps[k], "leg_max_ground_m", file, wk);
    w.leg_min_ground_m = optionalNumber(wps[k], "leg_min_ground_m", file, wk);
    const geometry::Cell cell = cellOf(wps[k], file, wk);
    const int index = integer(wps[k], "track_index", file, wk);
    const json flag = wps[k].value("terrain_following", json(false));
    if (!flag.is_boolean()) {
      throw InputError(file, "key '" + wk + "terrain_following' must be true or false");
    }
    const bool on_track = !flag.get<bool>();

    if (!geometry::cellAt(m.spec, w.xy)) {
      throw InputError(file, at + "position " + xyText(w.xy) + " is outside the map (x " +
                                 metresText(m.spec.minX()) + " .. " + metresText(m.spec.maxX()) +
                                 ", y " + metresText(m.spec.minY()) + " .. " +
                                 metresText(m.spec.maxY()) + " m in the map CRS)");
    }
    if (!m.spec.contains(cell) || !inCell(m.spec, cell, w.xy)) {
      throw InputError(file, at + "position " + xyText(w.xy) + " is not in its cell " +
                                 cellText(cell));
    }
    if (index < 0 || static_cast<std::size_t>(index) >= track.size()) {
      throw InputError(file, at + "track_index " + std::to_string(index) + " is not a point of "
                                 "the track (0 .. " + std::to_string(track.size() - 1) + ")");
    }
    if (k > 0 && w.time_s <= u.waypoints.back().time_s) {
      throw InputError(file, at + "time " + secondsText(w.time_s) + " is not after the previous "
                                 "waypoint's " + secondsText(u.waypoints.back().time_s));
    }
    const std::size_t first_or_last = k == 0 ? 0 : track.size() - 1;
    if ((k == 0 || k + 1 == wps.size()) &&
        (!on_track || static_cast<std::size_t>(index) != first_or_last)) {
      throw InputError(file, at + "the " + std::string(k == 0 ? "first" : "last") +
                                 " waypoint must be the track's " + (k == 0 ? "first" : "last") +
                                 " point (track_index " + std::to_string(first_or_last) + ")");
    }
    if (on_track) {
      const TrackStep& p = track[static_cast<std::size_t>(index)];
      if (last_on_track && index <= previous) {
        throw InputError(file, at + "track_index " + std::to_string(index) + " does not come "
                                   "after the previous waypoint's " + std::to_string(previous));
      }
      if (p.cell != cell || (p.xy - w.xy).norm() > kPositionToleranceM ||
          std::abs(p.t_s - w.time_s) > kTimeToleranceS) {
        throw InputError(file, at + "cell " + cellText(cell) + ", position " + xyText(w.xy) +
                                   " at " + secondsText(w.time_s) + " is not the track point it "
                                   "names (track_index " + std::to_string(index) + ": cell " +
                                   cellText(p.cell) + " at " + secondsText(p.t_s) + ")");
      }
      for (const std::size_t f : following) {
        const Eigen::Vector2d& a = u.waypoints[*last_on_track].xy;
        if (distanceToSegment(u.waypoints[f].xy, a, w.xy) > kPositionToleranceM) {
          throw InputError(file, name + ", waypoint " + std::to_string(f + 1) + " (" + where +
                                     "waypoints[" + std::to_string(f) + "]): a terrain-following "
                                     "waypoint off the leg from waypoint " +
                                     std::to_string(*last_on_track + 1) + " to waypoint " +
                                     std::to_string(k + 1));
        }
      }
      following.clear();
      last_on_track = k;
      previous = index;
    } else {
      if (index != previous) {
        throw InputError(file, at + "a terrain-following waypoint must carry the track_index of "
                                   "the leg's first waypoint (" + std::to_string(previous) + ")");
      }
      following.push_back(k);
    }
    u.waypoints.push_back(w);
  }
  return u;
}

/// How the exported altitudes were chosen, for stdout.
std::string altitudeSummary(const ExportMission& m) {
  const bool dem = std::any_of(m.uavs.begin(), m.uavs.end(), [](const ExportUav& u) {
    return u.waypoints.front().ground_m.has_value();
  });
  std::string s = "altitude: planned " + metresText(m.altitude_m) +
                  (m.altitude_is_amsl ? " m above mean sea level" : " m above ground level");
  if (!m.altitude_is_amsl) {
    s += dem ? "; each waypoint at that height above the highest ground of its legs (map "
               "elevation band)"
             : "; no DEM in the map, so flown at that height above the take-off point "
               "(terrain assumed flat)";
  }
  s += m.altitude_frame == AltitudeFrame::Amsl ? "; autopilot files use AMSL (MAV_FRAME_GLOBAL)"
                                               : "; autopilot files use heights above the "
                                                 "take-off point (MAV_FRAME_GLOBAL_RELATIVE_ALT)";
  const ExportUav& first = m.uavs.front();
  if (first.home_amsl_m) {
    s += m.home_from_option ? "; take-off altitude " + metresText(*first.home_amsl_m) +
                                  " m AMSL (--home-alt-m)"
                            : "; take-off altitude from the DEM at each UAV's start";
  }
  return s + "\n";
}

}  // namespace

const std::vector<std::string>& exportFormatNames() {
  static const std::vector<std::string> names = {"plan", "wpl", "kml", "geojson", "gpx", "csv"};
  return names;
}

ExportFormat exportFormatFromName(const std::string& name) {
  const auto& names = exportFormatNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<ExportFormat>(i);
  }
  throw std::out_of_range("unknown export format '" + name + "'");
}

json mapSidecarJson(const geometry::GridSpec& spec,
                    const std::vector<geometry::Polygon>& obstacles,
                    const std::string& bundle_path) {
  auto ringJson = [](const geometry::Ring& r) {
    json a = json::array();
    for (const auto& p : r) a.push_back({p.x(), p.y()});
    return a;
  };
  json polys = json::array();
  for (const auto& p : obstacles) {
    json holes = json::array();
    for (const auto& h : p.holes) holes.push_back(ringJson(h));
    polys.push_back({{"outer", ringJson(p.outer)}, {"holes", std::move(holes)}});
  }
  json j;
  j["format"] = "deroa-map/1";
  j["bundle"] = bundle_path;
  j["crs_wkt"] = spec.crs_wkt;
  j["grid"] = {{"rows", spec.rows},
               {"cols", spec.cols},
               {"cell_size_m", spec.cell_size},
               {"origin_xy", {spec.origin.x(), spec.origin.y()}}};
  j["obstacles"] = std::move(polys);
  j["conventions"] = {{"obstacles", "polygons of the bundle's obstacles.geojson, map CRS [m]; "
                                    "outer ring counter-clockwise, holes clockwise, open rings"}};
  return j;
}

ExportMission prepareMission(const json& mission,
                             const json& map,
                             const json* metrics,
                             const std::string& source,
                             const ExportOptions& options) {
  const std::string mission_file = (fs::path(source) / "mission.json").string();
  const std::string map_file = (fs::path(source) / "map.json").string();
  ExportMission out;
  out.source = source;
  out.margin_m = options.margin_m;
  out.altitude_frame = options.altitude_frame;
  out.home_from_option = options.home_altitude_amsl_m.has_value();

  if (!mission.is_object() || mission.value("format", json()) != "deroa-mission/1") {
    throw InputError(mission_file,
                     "not a deroa mission (expected \"format\": \"deroa-mission/1\")");
  }
  if (!map.is_object() || map.value("format", json()) != "deroa-map/1") {
    throw InputError(map_file, "not a deroa map sidecar (expected \"format\": \"deroa-map/1\")");
  }

  // --- the map: CRS, grid, obstacles ---
  const json& crs = member(map, "crs_wkt", map_file, "");
  if (!crs.is_string()) throw InputError(map_file, "key 'crs_wkt' must be a string");
  out.spec.crs_wkt = crs.get<std::string>();
  const json& grid = member(map, "grid", map_file, "");
  out.spec.rows = integer(grid, "rows", map_file, "grid.");
  out.spec.cols = integer(grid, "cols", map_file, "grid.");
  out.spec.cell_size = number(grid, "cell_size_m", map_file, "grid.");
  out.spec.origin = point(member(grid, "origin_xy", map_file, "grid."), map_file, "grid.origin_xy");
  if (out.spec.rows <= 0 || out.spec.cols <= 0 || out.spec.cell_size <= 0.0) {
    throw InputError(map_file, "key 'grid' must have rows, cols and cell_size_m > 0");
  }
  const json& mgrid = member(mission, "grid", mission_file, "");
  if (integer(mgrid, "rows", mission_file, "grid.") != out.spec.rows ||
      integer(mgrid, "cols", mission_file, "grid.") != out.spec.cols ||
      number(mgrid, "cell_size_m", mission_file, "grid.") != out.spec.cell_size) {
    throw InputError(map_file, "grid differs from the one in mission.json (files of two runs?)");
  }
  const json& polys = array(map, "obstacles", map_file, "");
  for (std::size_t i = 0; i < polys.size(); ++i) {
    const std::string where = "obstacles[" + std::to_string(i) + "]";
    geometry::Polygon p;
    p.outer = ring(member(polys[i], "outer", map_file, where + "."), map_file, where + ".outer");
    const json& holes = array(polys[i], "holes", map_file, where + ".");
    for (std::size_t h = 0; h < holes.size(); ++h) {
      p.holes.push_back(ring(holes[h], map_file, where + ".holes[" + std::to_string(h) + "]"));
    }
    out.obstacles.push_back(geometry::validatedPolygon(std::move(p), map_file + ": " + where));
  }

  // --- the mission: scenario and UAV paths ---
  const json& scenario = member(mission, "scenario", mission_file, "");
  out.altitude_m = number(scenario, "altitude_m", mission_file, "scenario.");
  if (scenario.contains("altitude_reference")) {  // absent in files of older deroa: AGL
    const json& ref = scenario["altitude_reference"];
    if (ref != "agl" && ref != "amsl") {
      throw InputError(mission_file, "key 'scenario.altitude_reference' must be \"agl\" or "
                                     "\"amsl\", found " + ref.dump());
    }
    out.altitude_is_amsl = ref == "amsl";
  }
  if (const auto climb = optionalNumber(scenario, "max_climb_deg", mission_file, "scenario.")) {
    if (!(*climb > 0.0 && *climb <= 90.0)) {
      throw InputError(mission_file, "key 'scenario.max_climb_deg' must lie in (0, 90], found " +
                                         metresText(*climb));
    }
    out.max_climb_deg = *climb;
  }
  out.speed_mps = number(scenario, "speed_mps", mission_file, "scenario.");
  out.duration_s = number(scenario, "duration_s", mission_file, "scenario.");
  const json& seed = member(scenario, "seed", mission_file, "scenario.");
  if (!seed.is_number_unsigned() && !seed.is_number_integer()) {
    throw InputError(mission_file, "key 'scenario.seed' must be an integer");
  }
  out.seed = seed.get<std::uint64_t>();
  const json& uavs = array(mission, "uavs", mission_file, "");
  if (uavs.empty()) throw InputError(mission_file, "key 'uavs' is empty: nothing to export");
  std::map<int, std::size_t> index_of_id;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    out.uavs.push_back(readUav(uavs[i], "uavs[" + std::to_string(i) + "].", out, mission_file));
    const auto [at, fresh] = index_of_id.emplace(out.uavs.back().id, i);
    if (!fresh) {
      throw InputError(mission_file, "UAV id " + std::to_string(out.uavs.back().id) +
                                         " is given twice (uavs[" + std::to_string(at->second) +
                                         "] and uavs[" + std::to_string(i) + "]); ids must be "
                                         "unique");
    }
  }
  if (metrics != nullptr && metrics->is_object() &&
      metrics->contains("discovery_probability_eq9")) {
    const json& d = (*metrics)["discovery_probability_eq9"];
    if (d.is_object() && d.contains("fleet") && d["fleet"].is_number()) {
      out.fleet_discovery_probability = d["fleet"].get<double>();
    }
  }

  // --- obstacle check of every simplified leg (CGAL), before anything is converted ---
  const std::vector<geometry::Polygon> no_fly =
      geometry::bufferedUnion(out.obstacles, options.margin_m);
  std::ostringstream margin;
  margin << options.margin_m;
  for (ExportUav& u : out.uavs) {
    u.min_clearance_m = std::numeric_limits<double>::infinity();
    const std::size_t n = u.waypoints.size();
    for (std::size_t k = 0; k + 1 < std::max<std::size_t>(n, 2); ++k) {
      const Eigen::Vector2d& a = u.waypoints[k].xy;
      const Eigen::Vector2d& b = u.waypoints[std::min(k + 1, n - 1)].xy;
      if (!no_fly.empty() && !geometry::segmentIsClear(no_fly, a, b)) {
        const std::string leg = n == 1 ? "waypoint 1 " + xyText(a)
                                       : "leg " + std::to_string(k + 1) + " (waypoint " +
                                             std::to_string(k + 1) + " " + xyText(a) +
                                             " to waypoint " + std::to_string(k + 2) + " " +
                                             xyText(b) + ")";
        throw InputError(mission_file, "UAV " + std::to_string(u.id) + ": " + leg +
                                           " crosses an obstacle grown by the safety margin of " +
                                           margin.str() + " m; nothing exported");
      }
      if (!out.obstacles.empty()) {
        u.min_clearance_m =
            std::min(u.min_clearance_m, geometry::segmentClearance(out.obstacles, a, b));
      }
    }
  }

  for (ExportUav& u : out.uavs) resolveAltitudes(out, u, options, mission_file);

  // --- georeference everything with one PROJ transformation ---
  std::vector<Eigen::Vector2d> xy;
  for (const auto& u : out.uavs) {
    for (const auto& w : u.waypoints) xy.push_back(w.xy);
  }
  const geometry::Ring extent = extentRing(out.spec);
  xy.insert(xy.end(), extent.begin(), extent.end());
  for (const auto& p : no_fly) {
    xy.insert(xy.end(), p.outer.begin(), p.outer.end());
    for (const auto& h : p.holes) xy.insert(xy.end(), h.begin(), h.end());
  }
  const std::vector<Eigen::Vector2d> ll = geometry::toLonLat(xy, out.spec.crs_wkt, map_file);
  std::size_t next = 0;
  auto take = [&](std::size_t count) {
    geometry::Ring r(ll.begin() + static_cast<std::ptrdiff_t>(next),
                     ll.begin() + static_cast<std::ptrdiff_t>(next + count));
    next += count;
    return r;
  };
  for (auto& u : out.uavs) {
    for (auto& w : u.waypoints) w.lon_lat = ll[next++];
  }
  out.search_area.outer = take(extent.size());
  orient(out.search_area.outer, true);
  for (const auto& p : no_fly) {
    LonLatPolygon q;
    q.outer = take(p.outer.size());
    orient(q.outer, true);
    for (const auto& h : p.holes) {
      q.holes.push_back(take(h.size()));
      orient(q.holes.back(), false);
    }
    out.no_fly.push_back(std::move(q));
  }
  return out;
}

ExportMission loadMissionDir(const fs::path& dir, const ExportOptions& options) {
  geometry::requireFolder(dir, "the output folder of deroa plan", "mission folder not found");
  const fs::path mission_file = dir / "mission.json";
  const fs::path map_file = dir / "map.json";
  geometry::requireRegularFile(mission_file, "a JSON file",
                               "not found (is this the output folder of deroa plan?)");
  geometry::requireRegularFile(map_file, "a JSON file",
                               "not found: the mission was planned by a deroa without export "
                               "support; run deroa plan again");
  std::error_code ec;
  const json mission = readJson(mission_file);
  const json map = readJson(map_file);
  json metrics;
  const fs::path metrics_file = dir / "metrics.json";
  if (fs::exists(metrics_file, ec)) metrics = readJson(metrics_file);
  return prepareMission(mission, map, metrics.is_null() ? nullptr : &metrics, dir.string(),
                        options);
}

void writeAllOrNothing(const fs::path& dir, const std::vector<ExportFile>& files) {
  std::error_code ec;
  fs::path created;  // the topmost folder this call creates, removed again on failure
  if (!fs::exists(dir, ec)) {
    for (fs::path p = dir; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      created = p;
      if (p == p.parent_path()) break;
    }
    fs::create_directories(dir, ec);
    if (ec) {
      throw InputError(dir.string(), "cannot create the output folder (" + ec.message() + ")");
    }
  } else if (!fs::is_directory(dir, ec)) {
    throw InputError(dir.string(), "output location exists and is not a folder");
  }
  std::vector<fs::path> tmps;
  try {
    for (const ExportFile& f : files) {
      tmps.push_back(geometry::temporarySibling(dir / f.name));
      try {
        geometry::writeTextFile(tmps.back(), f.text);
      } catch (const Error& e) {  // name the file asked for, not its temporary
        std::string what = e.what();
        const std::string tmp = tmps.back().string();
        if (what.rfind(tmp, 0) == 0) what.replace(0, tmp.size(), (dir / f.name).string());
        throw Error(what);
      }
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
      fs::rename(tmps[i], dir / files[i].name, ec);
      if (ec) {
        throw InputError(dir.string(), "cannot write " + files[i].name + " (" + ec.message() + ")");
      }
    }
  } catch (...) {
    for (const auto& t : tmps) fs::remove(t, ec);
    if (!created.empty()) fs::remove_all(created, ec);
    throw;
  }
}

std::string clearanceSummary(const ExportMission& mission) {
  std::ostringstream s;
  s << std::fixed;
  s.precision(1);
  s << "obstacle check: every leg clear of the obstacles grown by " << mission.margin_m
    << " m (" << mission.obstacles.size() << " obstacle polygons)\n";
  for (const auto& u : mission.uavs) {
    const std::size_t n = u.waypoints.size();
    s << "  UAV " << u.id << " (" << u.status << "): " << n << " waypoints, "
      << (n > 0 ? n - 1 : 0) << " legs, minimum clearance to the nearest obstacle ";
    if (std::isinf(u.min_clearance_m)) {
      s << "n/a (no obstacles)";
    } else {
      s << u.min_clearance_m << " m";
    }
    if (u.min_ground_clearance_m) {
      s << "; height above the ground crossed: lowest " << *u.min_ground_clearance_m << " m";
      if (u.max_height_above_ground_m) {
        s << ", highest at most " << metresText(*u.max_height_above_ground_m) << " m";
      }
    }
    if (u.steepest_leg_deg && std::abs(*u.steepest_leg_deg) > 0.05) {
      s << "; steepest leg " << std::abs(*u.steepest_leg_deg) << " deg "
        << (*u.steepest_leg_deg > 0 ? "climbing" : "descending") << " (leg " << u.steepest_leg
        << "; limit " << mission.max_climb_deg << " deg, fleet.max_climb_deg";
      if (u.raised_for_climb > 0) s << ", " << u.raised_for_climb << " waypoints raised for it";
      s << ")";
    }
    s << "\n";
  }
  s << altitudeSummary(mission);
  return s.str();
}

DefaultExports defaultPlanExports(const json& mission,
                                  const json& map,
                                  const json& metrics,
                                  const std::string& source) {
  DefaultExports out;
  const ExportOptions options;
  std::optional<ExportMission> m;
  try {
    m = prepareMission(mission, map, &metrics, source, options);
  } catch (const InputError& e) {
    out.problem = e.what();
    return out;
  }
  // GeoJSON needs no autopilot altitude frame: it stays when the .plan files cannot be made.
  for (const ExportFormat f : {ExportFormat::GeoJson, ExportFormat::Plan}) {
    try {
      auto files = renderFormat(*m, f, options);
      out.files.insert(out.files.end(), files.begin(), files.end());
    } catch (const InputError& e) {
      out.problem = e.what();
    }
  }
  return out;
}

}  // namespace deroa::cli
