// SPDX-License-Identifier: MIT
#include "deroa/planner/mission_document.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/geometry/iso_time.hpp"
#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/planner.hpp"

namespace deroa::planner {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kMissionFormat = "deroa-mission/1";
constexpr const char* kMapFormat = "deroa-map/1";

// mission.json rounds positions to 1 mm and times to 1 ms.
constexpr double kPositionToleranceM = 0.002;
constexpr double kTimeToleranceS = 0.002;

/// Rounds to a fixed number of decimals so the JSON text does not depend on last-bit noise
/// in the printed doubles (times to 1 ms, coordinates to 1 mm).
double round3(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

std::optional<double> round3(const std::optional<double>& v) {
  return v ? std::optional<double>(round3(*v)) : std::nullopt;
}

Eigen::Vector2d round3(const Eigen::Vector2d& p) {
  return {round3(p.x()), round3(p.y())};
}

json optionalNumber(const std::optional<double>& v) {
  return v ? json(round3(*v)) : json(nullptr);
}

/// A UAV's results as mission.json holds them (times to 1 ms, positions to 1 mm), so that a
/// document made in process and one read back from its files are the same.
UavResult asWritten(UavResult u) {
  u.failure_time_s = round3(u.failure_time_s);
  u.path_length_m = round3(u.path_length_m);
  for (TrackPoint& p : u.track) {
    p.time_s = round3(p.time_s);
    p.xy = round3(p.xy);
  }
  const auto rounded = [](std::vector<Waypoint>& waypoints) {
    for (Waypoint& w : waypoints) {
      w.time_s = round3(w.time_s);
      w.xy = round3(w.xy);
      w.ground_m = round3(w.ground_m);
      w.leg_max_ground_m = round3(w.leg_max_ground_m);
      w.leg_min_ground_m = round3(w.leg_min_ground_m);
    }
  };
  rounded(u.waypoints);
  for (Sortie& s : u.sorties) rounded(s.waypoints);
  return u;
}

TargetResult asWritten(TargetResult t) {
  t.xy = round3(t.xy);
  t.first_detection_s = round3(t.first_detection_s);
  return t;
}

json ringJson(const geometry::Ring& r) {
  json a = json::array();
  for (const auto& p : r) a.push_back({p.x(), p.y()});
  return a;
}

// --- writing ----------------------------------------------------------------------------------

json trackJson(const std::vector<TrackPoint>& track) {
  json out = json::array();
  for (const auto& p : track) {
    json jp = {{"t_s", round3(p.time_s)}, {"row", p.cell.row},     {"col", p.cell.col},
               {"heading", p.heading},    {"x", round3(p.xy.x())}, {"y", round3(p.xy.y())}};
    if (p.sortie != 1) jp["sortie"] = p.sortie;
    if (!p.sensing) jp["sensing"] = false;
    out.push_back(std::move(jp));
  }
  return out;
}

json waypointsJson(const std::vector<Waypoint>& waypoints) {
  json out = json::array();
  for (const auto& w : waypoints) {
    json jw = {{"t_s", round3(w.time_s)}, {"row", w.cell.row},     {"col", w.cell.col},
               {"x", round3(w.xy.x())},   {"y", round3(w.xy.y())}, {"track_index", w.track_index}};
    if (w.ground_m) jw["ground_m"] = round3(*w.ground_m);
    if (w.leg_max_ground_m) jw["leg_max_ground_m"] = round3(*w.leg_max_ground_m);
    if (w.leg_min_ground_m) jw["leg_min_ground_m"] = round3(*w.leg_min_ground_m);
    if (w.terrain_following) jw["terrain_following"] = true;
    out.push_back(std::move(jw));
  }
  return out;
}

json gridJson(const geometry::GridSpec& spec) {
  return {{"rows", spec.rows},
          {"cols", spec.cols},
          {"cell_size_m", spec.cell_size},
          {"origin_xy", {spec.origin.x(), spec.origin.y()}}};
}

// --- strict reading: every miss names the file and the key path -------------------------------

/// One JSON file of the folder being read, for messages.
struct Reader {
  std::string file;

  const json& member(const json& j, const char* key, const std::string& path) const {
    if (!j.is_object() || !j.contains(key)) {
      throw InputError(file, "key '" + path + key + "' is missing");
    }
    return j.at(key);
  }

  double number(const json& j, const char* key, const std::string& path) const {
    const json& v = member(j, key, path);
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      throw InputError(file, "key '" + path + key + "' must be a finite number, found " + v.dump());
    }
    return v.get<double>();
  }

  int integer(const json& j, const char* key, const std::string& path) const {
    const json& v = member(j, key, path);
    if (!v.is_number_integer() || v.get<std::int64_t>() < std::numeric_limits<int>::min() ||
        v.get<std::int64_t>() > std::numeric_limits<int>::max()) {
      throw InputError(file, "key '" + path + key +
                                 "' must be an integer of at most 9 digits, found " + v.dump());
    }
    return v.get<int>();
  }

  /// A number that may be absent or null (then empty).
  std::optional<double> optionalNumber(const json& j, const char* key,
                                       const std::string& path) const {
    if (!j.is_object() || !j.contains(key) || j.at(key).is_null()) return std::nullopt;
    return number(j, key, path);
  }

  bool flag(const json& j, const char* key, const std::string& path, bool if_absent) const {
    if (!j.is_object() || !j.contains(key)) return if_absent;
    const json& v = j.at(key);
    if (!v.is_boolean()) throw InputError(file, "key '" + path + key + "' must be true or false");
    return v.get<bool>();
  }

  const json& array(const json& j, const char* key, const std::string& path) const {
    const json& v = member(j, key, path);
    if (!v.is_array()) throw InputError(file, "key '" + path + key + "' must be an array");
    return v;
  }

  Eigen::Vector2d point(const json& v, const std::string& where) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      throw InputError(file, "'" + where + "' must be an [x, y] pair, found " + v.dump());
    }
    return {v[0].get<double>(), v[1].get<double>()};
  }

  geometry::Ring ring(const json& v, const std::string& where) const {
    if (!v.is_array()) throw InputError(file, "'" + where + "' must be an array of [x, y]");
    geometry::Ring r;
    for (std::size_t i = 0; i < v.size(); ++i) {
      r.push_back(point(v[i], where + "[" + std::to_string(i) + "]"));
    }
    return r;
  }

  geometry::Cell cell(const json& j, const std::string& path) const {
    return {integer(j, "row", path), integer(j, "col", path)};
  }

  geometry::GridSpec grid(const json& doc) const {
    const json& g = member(doc, "grid", "");
    geometry::GridSpec spec;
    spec.rows = integer(g, "rows", "grid.");
    spec.cols = integer(g, "cols", "grid.");
    spec.cell_size = number(g, "cell_size_m", "grid.");
    spec.origin = point(member(g, "origin_xy", "grid."), "grid.origin_xy");
    if (spec.rows <= 0 || spec.cols <= 0 || spec.cell_size <= 0.0) {
      throw InputError(file, "key 'grid' must have rows, cols and cell_size_m > 0");
    }
    return spec;
  }
};

std::string cellText(geometry::Cell c) {
  return "[" + std::to_string(c.row) + ", " + std::to_string(c.col) + "]";
}

std::string xyText(const Eigen::Vector2d& p) {
  return "(" + geometry::formatCoordinate(p.x()) + ", " + geometry::formatCoordinate(p.y()) + ")";
}

std::string secondsText(double t) {
  return geometry::formatFixed(t, 3) + " s";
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

/// The cell track of one UAV: on the map, at cell centres, one step along its heading to a
/// neighbouring cell at a time, times increasing from 0 to at most the mission's duration.
/// `name` is "UAV <id>".
std::vector<TrackPoint> readTrack(const Reader& in, const json& ju, const std::string& where,
                                  const std::string& name, const geometry::GridSpec& spec,
                                  double duration_s) {
  const json& points = in.array(ju, "track", where);
  if (points.empty()) throw InputError(in.file, "key '" + where + "track' is empty");
  std::vector<TrackPoint> track;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::string wk = where + "track[" + std::to_string(k) + "].";
    const std::string at =
        name + ", track point " + std::to_string(k) + " (" + wk.substr(0, wk.size() - 1) + "): ";
    TrackPoint p;
    p.cell = in.cell(points[k], wk);
    p.heading = in.integer(points[k], "heading", wk);
    p.time_s = in.number(points[k], "t_s", wk);
    p.xy = {in.number(points[k], "x", wk), in.number(points[k], "y", wk)};
    p.sensing = in.flag(points[k], "sensing", wk, true);
    if (points[k].contains("sortie")) p.sortie = in.integer(points[k], "sortie", wk);
    const int sortie_before = k == 0 ? 1 : track.back().sortie;
    if (p.sortie != sortie_before && p.sortie != sortie_before + 1) {
      throw InputError(in.file, at + "sortie " + std::to_string(p.sortie) + " does not follow " +
                                    std::to_string(sortie_before) + " (sorties count up by one)");
    }
    // A new sortie takes off where the last one landed: no step between them.
    const bool takeoff = k > 0 && p.sortie != sortie_before;
    if (takeoff && p.cell != track.back().cell) {
      throw InputError(in.file, at + "sortie " + std::to_string(p.sortie) + " takes off at " +
                                    cellText(p.cell) + ", not where sortie " +
                                    std::to_string(sortie_before) + " landed (" +
                                    cellText(track.back().cell) + ")");
    }
    if (!spec.contains(p.cell)) {
      throw InputError(in.file, at + "cell " + cellText(p.cell) + " is off the map (" +
                                    std::to_string(spec.rows) + " x " + std::to_string(spec.cols) +
                                    " cells)");
    }
    if (p.heading < 0 || p.heading >= kHeadingCount) {
      throw InputError(in.file, at + "heading " + std::to_string(p.heading) +
                                    " is not one of 0 .. 7 (north, clockwise in 45 deg steps)");
    }
    if ((p.xy - geometry::cellCenter(spec, p.cell)).norm() > kPositionToleranceM) {
      throw InputError(in.file, at + "position " + xyText(p.xy) +
                                    " is not the centre of its cell " + cellText(p.cell));
    }
    if (k == 0 ? p.time_s < 0.0 : p.time_s <= track.back().time_s) {
      throw InputError(in.file, at + "time " + secondsText(p.time_s) +
                                    (k == 0 ? " is before the mission start"
                                            : " is not after the previous point's " +
                                                  secondsText(track.back().time_s)));
    }
    if (p.sensing && p.time_s > duration_s + kTimeToleranceS) {
      throw InputError(in.file, at + "time " + secondsText(p.time_s) +
                                    " is after the end of the mission (scenario.duration_s " +
                                    secondsText(duration_s) + ")");
    }
    if (k > 0 && !takeoff) {
      const geometry::Cell q = track.back().cell;
      const int dr = p.cell.row - q.row;
      const int dc = p.cell.col - q.col;
      if (std::max(std::abs(dr), std::abs(dc)) != 1) {
        throw InputError(in.file, at + "cell " + cellText(p.cell) +
                                      " is not a neighbour of the previous point's cell " +
                                      cellText(q));
      }
      if (dr != kHeadingDRow[static_cast<std::size_t>(p.heading)] ||
          dc != kHeadingDCol[static_cast<std::size_t>(p.heading)]) {
        throw InputError(in.file, at + "heading " + std::to_string(p.heading) +
                                      " is not the direction of the step from " + cellText(q) +
                                      " to " + cellText(p.cell));
      }
    }
    track.push_back(p);
  }
  return track;
}

/// The simplified path of one UAV, checked against its track (see readMissionDocument).
std::vector<Waypoint> readWaypoints(const Reader& in, const json& wps, const std::string& where,
                                    const std::string& name, const geometry::GridSpec& spec,
                                    const std::vector<TrackPoint>& track) {
  std::vector<Waypoint> out;
  std::optional<std::size_t> last_on_track;  // index of the latest track waypoint
  int previous = 0;                          // and its track_index
  std::vector<std::size_t> following;        // terrain-following waypoints since then
  for (std::size_t k = 0; k < wps.size(); ++k) {
    const std::string wk = where + "waypoints[" + std::to_string(k) + "].";
    const std::string at =
        name + ", waypoint " + std::to_string(k + 1) + " (" + wk.substr(0, wk.size() - 1) + "): ";
    Waypoint w;
    w.xy = {in.number(wps[k], "x", wk), in.number(wps[k], "y", wk)};
    w.time_s = in.number(wps[k], "t_s", wk);
    w.cell = in.cell(wps[k], wk);
    w.track_index = in.integer(wps[k], "track_index", wk);
    w.ground_m = in.optionalNumber(wps[k], "ground_m", wk);
    w.leg_max_ground_m = in.optionalNumber(wps[k], "leg_max_ground_m", wk);
    w.leg_min_ground_m = in.optionalNumber(wps[k], "leg_min_ground_m", wk);
    w.terrain_following = in.flag(wps[k], "terrain_following", wk, false);

    if (!geometry::cellAt(spec, w.xy)) {
      throw InputError(in.file, at + "position " + xyText(w.xy) + " is outside the map (x " +
                                    geometry::formatFixed(spec.minX(), 1) + " .. " +
                                    geometry::formatFixed(spec.maxX(), 1) + ", y " +
                                    geometry::formatFixed(spec.minY(), 1) + " .. " +
                                    geometry::formatFixed(spec.maxY(), 1) + " m in the map CRS)");
    }
    if (!spec.contains(w.cell) || !inCell(spec, w.cell, w.xy)) {
      throw InputError(in.file,
                       at + "position " + xyText(w.xy) + " is not in its cell " + cellText(w.cell));
    }
    const int index = w.track_index;
    if (index < 0 || static_cast<std::size_t>(index) >= track.size()) {
      throw InputError(in.file, at + "track_index " + std::to_string(index) +
                                    " is not a point of the track (0 .. " +
                                    std::to_string(track.size() - 1) + ")");
    }
    if (k > 0 && w.time_s <= out.back().time_s) {
      throw InputError(in.file, at + "time " + secondsText(w.time_s) +
                                    " is not after the previous waypoint's " +
                                    secondsText(out.back().time_s));
    }
    const std::size_t end = k == 0 ? 0 : track.size() - 1;
    if ((k == 0 || k + 1 == wps.size()) &&
        (w.terrain_following || static_cast<std::size_t>(index) != end)) {
      const std::string which = k == 0 ? "first" : "last";
      throw InputError(in.file, at + "the " + which + " waypoint must be the track's " + which +
                                    " point (track_index " + std::to_string(end) + ")");
    }
    if (!w.terrain_following) {
      const TrackPoint& p = track[static_cast<std::size_t>(index)];
      if (last_on_track && index <= previous) {
        throw InputError(in.file, at + "track_index " + std::to_string(index) +
                                      " does not come after the previous waypoint's " +
                                      std::to_string(previous));
      }
      if (p.cell != w.cell || (p.xy - w.xy).norm() > kPositionToleranceM ||
          std::abs(p.time_s - w.time_s) > kTimeToleranceS) {
        throw InputError(in.file, at + "cell " + cellText(w.cell) + ", position " + xyText(w.xy) +
                                      " at " + secondsText(w.time_s) +
                                      " is not the track point it names (track_index " +
                                      std::to_string(index) + ": cell " + cellText(p.cell) +
                                      " at " + secondsText(p.time_s) + ")");
      }
      for (const std::size_t f : following) {
        if (distanceToSegment(out[f].xy, out[*last_on_track].xy, w.xy) > kPositionToleranceM) {
          throw InputError(in.file, name + ", waypoint " + std::to_string(f + 1) + " (" + where +
                                        "waypoints[" + std::to_string(f) +
                                        "]): a terrain-following waypoint off the leg from "
                                        "waypoint " +
                                        std::to_string(*last_on_track + 1) + " to waypoint " +
                                        std::to_string(k + 1));
        }
      }
      following.clear();
      last_on_track = k;
      previous = index;
    } else {
      if (index != previous) {
        throw InputError(in.file, at +
                                      "a terrain-following waypoint must carry the "
                                      "track_index of the leg's first waypoint (" +
                                      std::to_string(previous) + ")");
      }
      following.push_back(k);
    }
    out.push_back(w);
  }
  return out;
}

/// A returning UAV (fleet.return_to_base): its track and, per sortie, the track points it
/// spans (in order, together the whole track) and its waypoints, checked as a track's.
UavResult withSorties(const Reader& in, const json& ju, const std::string& where,
                      const std::string& name, const geometry::GridSpec& spec, double duration_s,
                      UavResult u) {
  u.track = readTrack(in, ju, where, name, spec, duration_s);
  const json& sorties = in.array(ju, "sorties", where);
  if (sorties.empty()) throw InputError(in.file, "key '" + where + "sorties' is empty");
  int next = 0;
  for (std::size_t k = 0; k < sorties.size(); ++k) {
    const std::string sk = where + "sorties[" + std::to_string(k) + "].";
    Sortie s;
    s.first = in.integer(sorties[k], "first", sk);
    s.last = in.integer(sorties[k], "last", sk);
    s.landed = in.flag(sorties[k], "landed", sk, false);
    if (s.first != next || s.last < s.first || s.last >= static_cast<int>(u.track.size()) ||
        u.track[static_cast<std::size_t>(s.first)].sortie != static_cast<int>(k) + 1 ||
        u.track[static_cast<std::size_t>(s.last)].sortie != static_cast<int>(k) + 1) {
      throw InputError(in.file, "key '" + sk + "first'/'last' (" + std::to_string(s.first) + ", " +
                                    std::to_string(s.last) +
                                    ") are not the track points of sortie " +
                                    std::to_string(k + 1) + " following the previous one");
    }
    const std::vector<TrackPoint> part(u.track.begin() + s.first, u.track.begin() + s.last + 1);
    s.waypoints = readWaypoints(in, in.array(sorties[k], "waypoints", sk), sk, name, spec, part);
    if (s.waypoints.empty()) {
      throw InputError(in.file, "key '" + sk +
                                    "waypoints' is empty: a sortie flies from its "
                                    "take-off to its landing");
    }
    for (Waypoint& w : s.waypoints) w.track_index += s.first;
    u.waypoints.insert(u.waypoints.end(), s.waypoints.begin(), s.waypoints.end());
    u.sorties.push_back(std::move(s));
    next = u.sorties.back().last + 1;
  }
  if (next != static_cast<int>(u.track.size())) {
    throw InputError(in.file, "key '" + where + "sorties' ends at track point " +
                                  std::to_string(next - 1) + " of " +
                                  std::to_string(u.track.size() - 1));
  }
  return u;
}

UavResult readUav(const Reader& in, const json& ju, const std::string& where,
                  const geometry::GridSpec& spec, double duration_s) {
  UavResult u;
  u.id = in.integer(ju, "id", where);
  if (u.id < 1) throw InputError(in.file, "key '" + where + "id' must be >= 1 (1-based)");
  const std::string name = "UAV " + std::to_string(u.id);
  const json& status = in.member(ju, "status", where);
  const std::optional<UavStatus> known =
      status.is_string() ? uavStatusFromName(status.get<std::string>()) : std::nullopt;
  if (known) u.status = *known;
  if (!known) {
    throw InputError(in.file, "key '" + where +
                                  "status' must be \"Working\", \"Faulty\" or \"Landed\", "
                                  "found " +
                                  status.dump());
  }
  in.member(ju, "failure_time_s", where);
  u.failure_time_s = in.optionalNumber(ju, "failure_time_s", where);
  u.stopped_early = in.flag(ju, "stopped_early", where, false);
  u.turns_after = in.integer(ju, "turns_after_simplification", where);
  u.turns_before = in.integer(ju, "turns_before_simplification", where);
  u.path_length_m = in.number(ju, "path_length_m", where);
  if (ju.contains("group")) u.group = in.integer(ju, "group", where);
  if (u.group < 0) throw InputError(in.file, "key '" + where + "group' must be >= 0");
  if (ju.contains("sorties")) return withSorties(in, ju, where, name, spec, duration_s, u);
  const json& wps = in.array(ju, "waypoints", where);
  // A UAV that does not fly in this mission (failed before take-off, lost or landed before a
  // re-plan) has neither track nor waypoints.
  if (u.status != UavStatus::Working && wps.empty() && in.array(ju, "track", where).empty()) {
    return u;
  }
  if (wps.empty()) throw InputError(in.file, "key '" + where + "waypoints' is empty");
  u.track = readTrack(in, ju, where, name, spec, duration_s);
  u.waypoints = readWaypoints(in, wps, where, name, spec, u.track);
  return u;
}

std::vector<TargetResult> readTargets(const Reader& in, const json& mission) {
  std::vector<TargetResult> out;
  if (!mission.contains("targets")) return out;
  const json& targets = in.array(mission, "targets", "");
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::string where = "targets[" + std::to_string(i) + "].";
    TargetResult t;
    t.cell = in.cell(targets[i], where);
    t.xy = {in.number(targets[i], "x", where), in.number(targets[i], "y", where)};
    t.found = in.flag(targets[i], "found", where, false);
    t.first_detection_s = in.optionalNumber(targets[i], "first_detection_s", where);
    if (const auto by = in.optionalNumber(targets[i], "found_by", where)) {
      t.found_by = in.integer(targets[i], "found_by", where);
    }
    out.push_back(t);
  }
  return out;
}

ScenarioSummary readScenario(const Reader& in, const json& scenario) {
  ScenarioSummary s;
  s.altitude_m = in.number(scenario, "altitude_m", "scenario.");
  if (scenario.contains("altitude_reference")) {  // absent in files of older deroa: AGL
    const json& ref = scenario["altitude_reference"];
    if (ref != "agl" && ref != "amsl") {
      throw InputError(in.file,
                       "key 'scenario.altitude_reference' must be \"agl\" or \"amsl\", "
                       "found " +
                           ref.dump());
    }
    s.altitude_reference = ref == "amsl" ? AltitudeReference::Amsl : AltitudeReference::Agl;
  }
  if (const auto climb = in.optionalNumber(scenario, "max_climb_deg", "scenario.")) {
    if (!(*climb > 0.0 && *climb <= 90.0)) {
      throw InputError(in.file, "key 'scenario.max_climb_deg' must lie in (0, 90], found " +
                                    geometry::formatNumber(*climb));
    }
    s.max_climb_deg = *climb;
  }
  if (scenario.contains("start_time")) {
    const json& t = scenario["start_time"];
    if (!t.is_string() || !geometry::parseIsoTime(t.get<std::string>())) {
      throw InputError(in.file,
                       "key 'scenario.start_time' must be an ISO 8601 date-time with a "
                       "zone, found " +
                           t.dump());
    }
    s.start_time = t.get<std::string>();
  }
  s.speed_mps = in.number(scenario, "speed_mps", "scenario.");
  s.duration_s = in.number(scenario, "duration_s", "scenario.");
  const auto vehicle = [&](const json& j, const std::string& key) -> std::optional<VehicleType> {
    if (!j.contains("vehicle")) return std::nullopt;
    const json& v = j["vehicle"];
    if (v != "multirotor" && v != "fixed-wing") {
      throw InputError(in.file, "key '" + key +
                                    "vehicle' must be \"multirotor\" or "
                                    "\"fixed-wing\", found " +
                                    v.dump());
    }
    return v == "fixed-wing" ? VehicleType::FixedWing : VehicleType::Multirotor;
  };
  s.vehicle = vehicle(scenario, "scenario.");
  s.return_to_base = in.flag(scenario, "return_to_base", "scenario.", false);
  if (scenario.contains("groups")) {
    const json& groups = in.array(scenario, "groups", "scenario.");
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const std::string key = "scenario.groups[" + std::to_string(g) + "].";
      const json& name = in.member(groups[g], "name", key);
      if (!name.is_string()) throw InputError(in.file, "key '" + key + "name' must be a string");
      s.groups.push_back({name.get<std::string>(), vehicle(groups[g], key),
                          in.number(groups[g], "speed_mps", key),
                          in.number(groups[g], "altitude_m", key)});
    }
  }
  const json& seed = in.member(scenario, "seed", "scenario.");
  if (!seed.is_number_unsigned() && !seed.is_number_integer()) {
    throw InputError(in.file, "key 'scenario.seed' must be an integer");
  }
  s.seed = seed.get<std::uint64_t>();
  return s;
}

}  // namespace

json readJsonFile(const fs::path& file) {
  const std::string text = geometry::readInputFile(file, "a JSON file");
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(file.string(), std::string("not valid JSON (") + e.what() + ")");
  }
}

GroupSummary vehicleOf(const ScenarioSummary& summary, const UavResult& u) {
  if (static_cast<std::size_t>(u.group) < summary.groups.size()) {
    return summary.groups[static_cast<std::size_t>(u.group)];
  }
  return {"", summary.vehicle, summary.speed_mps, summary.altitude_m};
}

MissionDocument missionDocument(const MissionResult& result,
                                const std::vector<geometry::Polygon>& obstacles,
                                const std::string& bundle, const std::string& source,
                                const std::vector<geometry::Polygon>& search_area) {
  MissionDocument doc;
  doc.source = source;
  doc.spec = result.spec;
  doc.bundle = bundle;
  doc.obstacles = obstacles;
  doc.search_area = search_area;
  const MissionConfig& c = result.config;
  doc.summary.altitude_m = c.altitude_m;
  doc.summary.altitude_reference = c.altitude_reference;
  doc.summary.speed_mps = c.speed_mps;
  doc.summary.duration_s = round3(result.duration_s);
  doc.summary.seed = c.seed;
  doc.summary.max_climb_deg = c.max_climb_deg;
  doc.scenario = scenarioJson(result, false);
  doc.summary.vehicle = c.vehicle;
  doc.summary.return_to_base = c.return_to_base;
  for (int g = 0; g < static_cast<int>(c.groups.size()); ++g) {
    const MissionConfig v = groupConfig(c, g);
    doc.summary.groups.push_back({c.groups[static_cast<std::size_t>(g)].name,
                                  c.groups[static_cast<std::size_t>(g)].vehicle, v.speed_mps,
                                  v.altitude_m});
  }
  for (const UavResult& u : result.uavs) doc.uavs.push_back(asWritten(u));
  for (const TargetResult& t : result.targets) doc.targets.push_back(asWritten(t));
  doc.fleet_discovery_probability = result.metrics.discovery_probability;
  return doc;
}

json missionJson(const MissionDocument& doc) {
  json j;
  j["format"] = kMissionFormat;
  j["grid"] = gridJson(doc.spec);
  j["conventions"] = {{"cell", "[row, col], row 0 = north edge, col 0 = west edge"},
                      {"heading", "0 = north, clockwise in 45 degree steps (1 = NE ... 7 = NW)"},
                      {"xy",
                       "position in the grid CRS [m]: the cell centre, or for a "
                       "terrain_following waypoint a point on the leg"},
                      {"t_s", "mission time [s]"},
                      {"ground_m",
                       "waypoint cell's value of the map's elevation band [m AMSL]; "
                       "leg_max_ground_m / leg_min_ground_m: highest / lowest value "
                       "under the leg to the next waypoint (all only with a DEM)"},
                      {"terrain_following",
                       "true on a waypoint added along a leg so that an "
                       "AGL mission flies between altitude_m and altitude_m "
                       "+ scenario.terrain_following_m above the ground; "
                       "its track_index is that of the leg's first waypoint"}};
  j["scenario"] = doc.scenario;
  json uavs = json::array();
  for (const auto& u : doc.uavs) {
    json ju;
    ju["id"] = u.id;
    ju["status"] = uavStatusName(u.status);
    ju["failure_time_s"] = optionalNumber(u.failure_time_s);
    ju["stopped_early"] = u.stopped_early;
    ju["turns_before_simplification"] = u.turns_before;
    ju["turns_after_simplification"] = u.turns_after;
    ju["path_length_m"] = round3(u.path_length_m);
    if (u.group != 0) ju["group"] = u.group;
    ju["track"] = trackJson(u.track);
    if (u.sorties.empty()) {
      ju["waypoints"] = waypointsJson(u.waypoints);
    } else {
      json sorties = json::array();
      for (const Sortie& s : u.sorties) {
        // Waypoints by their index in the sortie's own part of the track.
        std::vector<Waypoint> own = s.waypoints;
        for (Waypoint& w : own) w.track_index -= s.first;
        sorties.push_back({{"first", s.first},
                           {"last", s.last},
                           {"landed", s.landed},
                           {"waypoints", waypointsJson(own)}});
      }
      ju["sorties"] = std::move(sorties);
    }
    uavs.push_back(std::move(ju));
  }
  j["uavs"] = std::move(uavs);
  json targets = json::array();
  for (const auto& t : doc.targets) {
    targets.push_back({{"row", t.cell.row},
                       {"col", t.cell.col},
                       {"x", round3(t.xy.x())},
                       {"y", round3(t.xy.y())},
                       {"found", t.found},
                       {"first_detection_s", optionalNumber(t.first_detection_s)},
                       {"found_by", t.found_by ? json(*t.found_by) : json(nullptr)}});
  }
  j["targets"] = std::move(targets);
  return j;
}

namespace {

json polygonsJson(const std::vector<geometry::Polygon>& polygons) {
  json polys = json::array();
  for (const auto& p : polygons) {
    json holes = json::array();
    for (const auto& h : p.holes) holes.push_back(ringJson(h));
    polys.push_back({{"outer", ringJson(p.outer)}, {"holes", std::move(holes)}});
  }
  return polys;
}

}  // namespace

json mapJson(const MissionDocument& doc) {
  json j;
  j["format"] = kMapFormat;
  j["bundle"] = doc.bundle;
  j["crs_wkt"] = doc.spec.crs_wkt;
  j["grid"] = gridJson(doc.spec);
  j["obstacles"] = polygonsJson(doc.obstacles);
  if (!doc.search_area.empty()) j["search_area"] = polygonsJson(doc.search_area);
  j["conventions"] = {{"obstacles",
                       "polygons of the bundle's obstacles.geojson, map CRS [m]; "
                       "outer ring counter-clockwise, holes clockwise, open rings"}};
  if (!doc.search_area.empty()) {
    j["conventions"]["search_area"] =
        "polygons of the bundle's search_area.geojson, as obstacles; nothing outside was entered "
        "or counted";
  }
  return j;
}

std::vector<std::pair<std::string, std::string>> missionFiles(const MissionDocument& doc) {
  return {{"mission.json", missionJson(doc).dump(1) + "\n"},
          {"map.json", mapJson(doc).dump(1) + "\n"}};
}

MissionDocument readMissionDocument(const json& mission, const json& map, const json* metrics,
                                    const std::string& source) {
  const Reader in_mission{(fs::path(source) / "mission.json").string()};
  const Reader in_map{(fs::path(source) / "map.json").string()};
  if (!mission.is_object() || mission.value("format", json()) != kMissionFormat) {
    throw InputError(in_mission.file, std::string("not a deroa mission (expected \"format\": \"") +
                                          kMissionFormat + "\")");
  }
  if (!map.is_object() || map.value("format", json()) != kMapFormat) {
    throw InputError(in_map.file, std::string("not a deroa map sidecar (expected \"format\": \"") +
                                      kMapFormat + "\")");
  }
  MissionDocument doc;
  doc.source = source;

  const json& crs = in_map.member(map, "crs_wkt", "");
  if (!crs.is_string()) throw InputError(in_map.file, "key 'crs_wkt' must be a string");
  doc.spec = in_map.grid(map);
  doc.spec.crs_wkt = crs.get<std::string>();
  const geometry::GridSpec planned = in_mission.grid(mission);
  if (planned.rows != doc.spec.rows || planned.cols != doc.spec.cols ||
      planned.cell_size != doc.spec.cell_size || planned.origin != doc.spec.origin) {
    throw InputError(in_map.file, "grid differs from the one in mission.json (files of two runs?)");
  }
  if (map.contains("bundle") && map["bundle"].is_string()) {
    doc.bundle = map["bundle"].get<std::string>();
  }
  auto polygons = [&](const char* key) {
    std::vector<geometry::Polygon> out;
    const json& polys = in_map.array(map, key, "");
    for (std::size_t i = 0; i < polys.size(); ++i) {
      const std::string where = std::string(key) + "[" + std::to_string(i) + "]";
      geometry::Polygon p;
      p.outer = in_map.ring(in_map.member(polys[i], "outer", where + "."), where + ".outer");
      const json& holes = in_map.array(polys[i], "holes", where + ".");
      for (std::size_t h = 0; h < holes.size(); ++h) {
        p.holes.push_back(in_map.ring(holes[h], where + ".holes[" + std::to_string(h) + "]"));
      }
      out.push_back(geometry::validatedPolygon(std::move(p), in_map.file + ": " + where));
    }
    return out;
  };
  doc.obstacles = polygons("obstacles");
  if (map.contains("search_area")) doc.search_area = polygons("search_area");

  doc.scenario = in_mission.member(mission, "scenario", "");
  doc.summary = readScenario(in_mission, doc.scenario);
  const json& uavs = in_mission.array(mission, "uavs", "");
  if (uavs.empty()) throw InputError(in_mission.file, "key 'uavs' is empty: nothing to export");
  std::map<int, std::size_t> index_of_id;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    doc.uavs.push_back(readUav(in_mission, uavs[i], "uavs[" + std::to_string(i) + "].", doc.spec,
                               doc.summary.duration_s));
    const auto [at, fresh] = index_of_id.emplace(doc.uavs.back().id, i);
    if (!fresh) {
      throw InputError(in_mission.file, "UAV id " + std::to_string(doc.uavs.back().id) +
                                            " is given twice (uavs[" + std::to_string(at->second) +
                                            "] and uavs[" + std::to_string(i) +
                                            "]); ids must be unique");
    }
  }
  for (std::size_t i = 0; i < doc.uavs.size(); ++i) {
    const int g = doc.uavs[i].group;
    if (g != 0 && g >= static_cast<int>(doc.summary.groups.size())) {
      throw InputError(in_mission.file, "key 'uavs[" + std::to_string(i) + "].group' is " +
                                            std::to_string(g) + ", but scenario.groups has " +
                                            std::to_string(doc.summary.groups.size()));
    }
  }
  doc.targets = readTargets(in_mission, mission);
  if (metrics != nullptr && metrics->is_object() &&
      metrics->contains("discovery_probability_eq9")) {
    const json& d = (*metrics)["discovery_probability_eq9"];
    if (d.is_object() && d.contains("fleet") && d["fleet"].is_number()) {
      doc.fleet_discovery_probability = d["fleet"].get<double>();
    }
  }
  return doc;
}

MissionDocument loadMissionFolder(const fs::path& dir) {
  geometry::requireFolder(dir, "the output folder of deroa plan", "mission folder not found");
  const fs::path mission_file = dir / "mission.json";
  const fs::path map_file = dir / "map.json";
  geometry::requireRegularFile(mission_file, "a JSON file",
                               "not found (is this the output folder of deroa plan?)");
  geometry::requireRegularFile(map_file, "a JSON file",
                               "not found: the mission was planned by a deroa without export "
                               "support; run deroa plan again");
  const json mission = readJsonFile(mission_file);
  const json map = readJsonFile(map_file);
  json metrics;
  std::error_code ec;
  const fs::path metrics_file = dir / "metrics.json";
  if (fs::exists(metrics_file, ec)) metrics = readJsonFile(metrics_file);
  return readMissionDocument(mission, map, metrics.is_null() ? nullptr : &metrics, dir.string());
}

}  // namespace deroa::planner
