// SPDX-License-Identifier: MIT
#include "deroa/export/mission_export.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "deroa/geometry/crs_transform.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/iso_time.hpp"

#include "altitudes.hpp"

namespace deroa::exporter {

namespace fs = std::filesystem;

namespace {

std::string xyText(const Eigen::Vector2d& p) {
  return "(" + geometry::formatCoordinate(p.x()) + ", " + geometry::formatCoordinate(p.y()) + ")";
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

ExportWaypoint exportWaypoint(const planner::Waypoint& p) {
  ExportWaypoint w;
  w.xy = p.xy;
  w.time_s = p.time_s;
  w.ground_m = p.ground_m;
  w.leg_max_ground_m = p.leg_max_ground_m;
  w.leg_min_ground_m = p.leg_min_ground_m;
  return w;
}

ExportUav exportUav(const planner::MissionDocument& doc, const planner::UavResult& r,
                    const ExportOptions& options) {
  ExportUav u;
  u.id = r.id;
  u.status = planner::uavStatusName(r.status);
  u.group = r.group;
  const planner::GroupSummary vehicle = planner::vehicleOf(doc.summary, r);
  u.vehicle = options.vehicle.value_or(vehicle.vehicle.value_or(planner::VehicleType::FixedWing));
  u.speed_mps = vehicle.speed_mps;
  u.altitude_m = vehicle.altitude_m;
  u.failure_time_s = r.failure_time_s;
  u.turns = r.turns_after;
  u.turns_before_simplification = r.turns_before;
  u.path_length_m = r.path_length_m;
  u.airborne_start = !r.waypoints.empty() && r.waypoints.front().time_s > 0.0;
  for (const planner::Sortie& s : r.sorties) {  // never empty (readMissionDocument checks)
    ExportSortie flight{u.waypoints.size(), u.waypoints.size() + s.waypoints.size(), s.landed};
    for (const planner::Waypoint& p : s.waypoints) u.waypoints.push_back(exportWaypoint(p));
    u.sorties.push_back(flight);
  }
  if (r.sorties.empty()) {
    for (const planner::Waypoint& p : r.waypoints) u.waypoints.push_back(exportWaypoint(p));
    u.sorties.push_back({0, u.waypoints.size(), false});
  }
  return u;
}

/// Every simplified leg of every sortie against the obstacles grown by the margin (`no_fly`),
/// and each UAV's smallest distance to the unbuffered obstacles.
/// @throws InputError naming `mission_file`, the UAV and the leg that crosses one.
void checkLegs(ExportMission& m, const std::vector<geometry::Polygon>& no_fly,
               const std::string& mission_file) {
  for (ExportUav& u : m.uavs) {
    u.min_clearance_m = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < u.sorties.size(); ++s) {
      const ExportWaypoint* w = u.waypoints.data() + u.sorties[s].begin;
      const std::size_t n = u.sorties[s].end - u.sorties[s].begin;
      for (std::size_t k = 0; k + 1 < std::max<std::size_t>(n, 2); ++k) {
        const Eigen::Vector2d& a = w[k].xy;
        const Eigen::Vector2d& b = w[std::min(k + 1, n - 1)].xy;
        if (!no_fly.empty() && !geometry::segmentIsClear(no_fly, a, b)) {
          const std::string leg =
              n == 1
                  ? "waypoint 1 " + xyText(a)
                  : "leg " + std::to_string(k + 1) + " (waypoint " + std::to_string(k + 1) + " " +
                        xyText(a) + " to waypoint " + std::to_string(k + 2) + " " + xyText(b) + ")";
          throw InputError(mission_file, detail::flightName(m, u, s) + ": " + leg +
                                             " crosses an obstacle grown by the safety margin of " +
                                             geometry::formatNumber(m.margin_m) +
                                             " m; nothing exported");
        }
        if (!m.obstacles.empty()) {
          u.min_clearance_m =
              std::min(u.min_clearance_m, geometry::segmentClearance(m.obstacles, a, b));
        }
      }
    }
  }
}

/// Waypoints, the search area (its polygons, or the map extent) and the no-fly zones in
/// WGS 84, with one PROJ transformation.
void georeference(ExportMission& m, const std::vector<geometry::Polygon>& no_fly,
                  std::vector<geometry::Polygon> search_area, const std::string& map_file) {
  std::vector<Eigen::Vector2d> xy;
  for (const auto& u : m.uavs) {
    for (const auto& w : u.waypoints) xy.push_back(w.xy);
  }
  if (search_area.empty()) search_area.push_back({extentRing(m.spec), {}});
  const std::vector<geometry::Polygon>& area = search_area;
  for (const std::vector<geometry::Polygon>* polygons : {&area, &no_fly}) {
    for (const auto& p : *polygons) {
      xy.insert(xy.end(), p.outer.begin(), p.outer.end());
      for (const auto& h : p.holes) xy.insert(xy.end(), h.begin(), h.end());
    }
  }
  const std::vector<Eigen::Vector2d> ll = geometry::toLonLat(xy, m.spec.crs_wkt, map_file);
  std::size_t next = 0;
  auto take = [&](std::size_t count) {
    geometry::Ring r(ll.begin() + static_cast<std::ptrdiff_t>(next),
                     ll.begin() + static_cast<std::ptrdiff_t>(next + count));
    next += count;
    return r;
  };
  for (auto& u : m.uavs) {
    for (auto& w : u.waypoints) w.lon_lat = ll[next++];
  }
  auto takePolygons = [&](const std::vector<geometry::Polygon>& polygons,
                          std::vector<LonLatPolygon>& out) {
    for (const auto& p : polygons) {
      LonLatPolygon q;
      q.outer = take(p.outer.size());
      orient(q.outer, true);
      for (const auto& h : p.holes) {
        q.holes.push_back(take(h.size()));
        orient(q.holes.back(), false);
      }
      out.push_back(std::move(q));
    }
  };
  takePolygons(area, m.search_area);  // in the order the points were queued
  takePolygons(no_fly, m.no_fly);
}

}  // namespace

ExportMission prepareExport(const planner::MissionDocument& doc, const ExportOptions& options) {
  const std::string mission_file = (fs::path(doc.source) / "mission.json").string();
  const std::string map_file = (fs::path(doc.source) / "map.json").string();
  ExportMission out;
  out.source = doc.source;
  out.spec = doc.spec;
  out.altitude_m = doc.summary.altitude_m;
  out.altitude_is_amsl = doc.summary.altitude_reference == planner::AltitudeReference::Amsl;
  out.altitude_frame = options.altitude_frame;
  out.home_from_option = options.home_altitude_amsl_m.has_value();
  out.max_climb_deg = doc.summary.max_climb_deg;
  out.duration_s = doc.summary.duration_s;
  // Sorties make files of their own even in a mission.json whose scenario does not say so.
  out.return_to_base = doc.summary.return_to_base ||
                       std::any_of(doc.uavs.begin(), doc.uavs.end(),
                                   [](const planner::UavResult& u) { return !u.sorties.empty(); });
  out.groups = doc.summary.groups;
  out.seed = doc.summary.seed;
  if (doc.summary.start_time) out.start_unix_s = geometry::parseIsoTime(*doc.summary.start_time);
  out.fleet_discovery_probability = doc.fleet_discovery_probability;
  out.obstacles = doc.obstacles;
  out.margin_m = options.margin_m;
  for (const planner::UavResult& u : doc.uavs) {  // the UAVs that fly in it
    if (!u.waypoints.empty()) out.uavs.push_back(exportUav(doc, u, options));
  }
  const std::vector<geometry::Polygon> no_fly =
      geometry::bufferedUnion(out.obstacles, options.margin_m);
  checkLegs(out, no_fly, mission_file);
  for (ExportUav& u : out.uavs) detail::resolveAltitudes(out, u, options, mission_file);
  georeference(out, no_fly, doc.search_area, map_file);
  return out;
}

std::string clearanceSummary(const ExportMission& mission) {
  std::ostringstream s;
  s << std::fixed;
  s.precision(1);
  s << "obstacle check: every leg clear of the obstacles grown by " << mission.margin_m << " m ("
    << mission.obstacles.size() << " obstacle polygons)\n";
  for (const auto& u : mission.uavs) {
    std::size_t legs = 0;
    int landed = 0;
    for (const ExportSortie& f : u.sorties) {
      legs += std::max<std::size_t>(f.end - f.begin, 1) - 1;
      landed += f.landed ? 1 : 0;
    }
    s << "  UAV " << u.id << " (" << u.status;
    if (!mission.groups.empty()) {
      s << ", group " << mission.groups[static_cast<std::size_t>(u.group)].name << ", "
        << planner::vehicleTypeName(u.vehicle);
    }
    if (mission.return_to_base) {
      s << ", " << u.sorties.size() << (u.sorties.size() == 1 ? " sortie, " : " sorties, ")
        << landed << " landed at home";
    }
    s << "): " << u.waypoints.size() << " waypoints, " << legs
      << " legs, minimum clearance to the nearest obstacle ";
    if (std::isinf(u.min_clearance_m)) {
      s << "n/a (no obstacles)";
    } else {
      s << u.min_clearance_m << " m";
    }
    if (u.min_ground_clearance_m) {
      s << "; height above the ground crossed: lowest " << *u.min_ground_clearance_m << " m";
      if (u.max_height_above_ground_m) {
        s << ", highest at most " << geometry::formatFixed(*u.max_height_above_ground_m, 1) << " m";
      }
    }
    if (u.steepest_leg_deg && std::abs(*u.steepest_leg_deg) > 0.05) {
      s << "; steepest leg " << std::abs(*u.steepest_leg_deg) << " deg "
        << (*u.steepest_leg_deg > 0 ? "climbing" : "descending") << " (leg " << u.steepest_leg;
      if (mission.return_to_base) s << " of sortie " << u.steepest_leg_sortie;
      s << "; limit " << mission.max_climb_deg << " deg, fleet.max_climb_deg";
      if (u.raised_for_climb > 0) s << ", " << u.raised_for_climb << " waypoints raised for it";
      s << ")";
    }
    s << "\n";
  }
  s << detail::altitudeSummary(mission);
  return s.str();
}

}  // namespace deroa::exporter
